// Raw keyboard input for the interactive subcommands (helm, console): no line buffering, no echo, reads that do not
// block; optionally the alternate screen with a hidden cursor. Everything is restored by the destructor.
#pragma once

#include <termios.h>

namespace shipsim::tools {

class RawTerminal {
 public:
  // `want`: try at all (the caller has checked that stdin, and stdout for the alternate screen, are terminals)
  RawTerminal(bool want, bool alternate_screen);
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  bool active() const { return active_; }

 private:
  termios saved_{};
  bool active_ = false, alternate_screen_ = false;
};

}  // namespace shipsim::tools
