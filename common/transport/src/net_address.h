// IPv4 address and ip:port parsing shared by the config and the participant.
#pragma once

#include <string>

namespace flatslide::transport {

bool is_ipv4(const std::string& s);
// "a.b.c.d:port" into its parts; false when malformed.
bool split_host_port(const std::string& s, std::string& host, int& port);

}  // namespace flatslide::transport
