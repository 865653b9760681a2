// Who this process is to other processes sharing a folder (short host name,
// pid, start time), and whether a process named that way still runs: what
// claims and temporary files record so a killed process's leftovers can be
// recognised as such.
#pragma once

#include <cstdint>
#include <string>

namespace camanim {

// The host name up to its first dot ("node12" for node12.cluster.org), or "unknown".
std::string short_host_name();

// Field 22 of /proc/PID/stat: the process's start time in clock ticks since
// boot, which tells a reused pid apart; 0 when unknown.
std::uint64_t process_start_of(long pid);

// Whether process `pid` of this host has ended (kill(pid, 0) fails with ESRCH).
// A pid that is alive may belong to a later process: compare process_start_of.
bool process_is_gone(long pid);

}  // namespace camanim
