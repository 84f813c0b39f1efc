#pragma once
// Whether anything accepts a TCP connection at the ROS master's host and port,
// within a deadline: roscpp's own calls to the master wait for as long as a
// connection attempt takes, so the link asks this first.

#include <chrono>
#include <string>

namespace handloco::ros {

// Empty: a connection was accepted; else why not (for the user).
std::string probe_tcp(const std::string& host, int port, std::chrono::milliseconds timeout);

}  // namespace handloco::ros
