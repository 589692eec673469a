// The robot's network settings: what the memory stick's WLAN configuration
// says (address, netmask, gateway, name servers, host name, ESSID) and how the
// emulator maps the robot's network onto the host's (port offset, bind
// address, routes).
//
// On the robot the wireless settings live in /MS/OPEN-R/SYSTEM/CONF/WLANCONF.TXT
// as KEY=VALUE lines (HOSTNAME, ETHER_IP, ETHER_NETMASK, IP_GATEWAY, ESSID,
// DNS_SERVER_1..3, DNS_DEFDNAME, ...). The emulator reads the same file and,
// next to it, HOSTS: the host table the name service answers from, one
// "ADDRESS NAME [ALIAS ...]" per line as in /etc/hosts, so that a robot's name
// lookups never depend on the PC's resolver.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace openr::net {

// An IPv4 address in host order, as IPAddress holds it.
using Ip4 = std::uint32_t;

// Parses dotted decimal; false for anything else.
bool ParseIp4(const std::string& text, Ip4* out);
std::string Ip4Text(Ip4 address);

struct HostEntry {
    Ip4 address = 0;
    std::string name;
    std::vector<std::string> aliases;
};

struct NetConfig {
    // From WLANCONF.TXT (defaults: the addresses Sony's samples assume, the
    // robot at 10.0.1.100 and the PC at 10.0.1.2).
    std::map<std::string, std::string> params;  // every KEY=VALUE, as read
    std::string hostname = "AIBO";
    Ip4 address = 0x0a000164;  // 10.0.1.100
    Ip4 netmask = 0xffffff00;
    Ip4 gateway = 0x0a000101;
    std::vector<Ip4> name_servers;
    std::string domain;
    std::string essid = "AIBONET";
    // The wireless card's settings (libERA201D1 reports them; the host's
    // network does not depend on them). Defaults: Sony's WLANDFLT.TXT.
    int ap_mode = 2;                // APMODE: 0 ad hoc demo mode, 1 infrastructure, 2 automatic
    int channel = 3;                // CHANNEL: 1..14, the ad hoc channel
    bool wep_enable = true;         // WEPENABLE: 0 or 1
    std::string wep_key = "AIBO2";  // WEPKEY
    std::vector<HostEntry> hosts;

    // The emulator's mapping onto the host.
    int port_offset = 0;               // robot port P is host port P + offset
    std::string bind_address = "127.0.0.1";
    std::map<Ip4, std::string> routes;  // robot-side address -> host address
    std::string default_route = "127.0.0.1";

    Ip4 Broadcast() const { return (address & netmask) | ~netmask; }
    // The host address a robot-side destination goes to.
    std::string RouteTo(Ip4 destination) const;
    // The registry value for antEnvInitGetParamMsg; empty if the key is unknown.
    std::string Param(const std::string& key) const;
    const HostEntry* FindHost(const std::string& name) const;
    const HostEntry* FindHost(Ip4 host_address) const;
};

// Reads WLANCONF.TXT and HOSTS from the tree's /MS/OPEN-R/SYSTEM/CONF (both
// optional). As on the robot, WLANDFLT.TXT is read instead when there is no
// WLANCONF.TXT. Bad lines are reported as FILE:LINE: error: ... in errors.
NetConfig LoadNetConfig(const std::filesystem::path& ms_root, std::vector<std::string>* errors);

// Parses the two files' texts (for tests); file names are for messages.
void ParseWlanConf(const std::string& text, const std::string& file, NetConfig* config,
                   std::vector<std::string>* errors);
void ParseHosts(const std::string& text, const std::string& file, NetConfig* config,
                std::vector<std::string>* errors);

}  // namespace openr::net
