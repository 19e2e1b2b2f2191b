#include "tools/common/raw_terminal.h"

#include <unistd.h>

#include <cstdio>

namespace shipsim::tools {

RawTerminal::RawTerminal(bool want, bool alternate_screen) : alternate_screen_(alternate_screen) {
  if (!want || tcgetattr(STDIN_FILENO, &saved_) != 0) return;
  termios raw = saved_;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  active_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  if (active_ && alternate_screen_) std::fputs("\x1b[?1049h\x1b[?25l\x1b[H\x1b[2J", stdout);
}

RawTerminal::~RawTerminal() {
  if (!active_) return;
  if (alternate_screen_) {
    std::fputs("\x1b[?25h\x1b[?1049l", stdout);
    std::fflush(stdout);
  }
  tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
}

}  // namespace shipsim::tools
