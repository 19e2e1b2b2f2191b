// The stop flag of the long-running subcommands (run, dds-echo, instructor, console, helm): SIGINT, SIGTERM and any
// further signals installed set it; the command polls it and stops cleanly, restoring the terminal and writing its
// files.
#pragma once

#include <atomic>
#include <initializer_list>

namespace shipsim::tools {

// Installs the handler for SIGINT, SIGTERM and `extra`. `restart`: interrupted system calls restart (SA_RESTART, as
// std::signal does) instead of failing with EINTR.
void InstallStopHandlers(std::initializer_list<int> extra = {}, bool restart = false);

// Set by the handlers, or by the command itself (a 'q' key).
std::atomic<bool>& StopFlag();

}  // namespace shipsim::tools
