// The robot's network settings from WLANCONF.TXT and HOSTS.
#include "net/net_config.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "aperios/ms_path.h"

namespace openr::net {

bool ParseIp4(const std::string& text, Ip4* out) {
    unsigned int part[4];
    char rest = 0;
    if (std::sscanf(text.c_str(), "%u.%u.%u.%u%c", &part[0], &part[1], &part[2], &part[3],
                    &rest) != 4) {
        return false;
    }
    Ip4 address = 0;
    for (unsigned int p : part) {
        if (p > 255) return false;
        address = (address << 8) | p;
    }
    *out = address;
    return true;
}

std::string Ip4Text(Ip4 a) {
    char text[16];
    std::snprintf(text, sizeof(text), "%u.%u.%u.%u", (a >> 24) & 0xff, (a >> 16) & 0xff,
                  (a >> 8) & 0xff, a & 0xff);
    return text;
}

namespace {

std::string Trim(const std::string& s) {
    size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    size_t e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::string Upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string ReadAll(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

void ParseWlanConf(const std::string& text, const std::string& file, NetConfig* config,
                   std::vector<std::string>* errors) {
    std::istringstream in(text);
    std::string line;
    int number = 0;
    auto error = [&](const std::string& message) {
        errors->push_back(file + ":" + std::to_string(number) + ": error: " + message);
    };
    while (std::getline(in, line)) {
        ++number;
        line = Trim(line);
        if (line.empty() || line[0] == '#') continue;
        size_t eq = line.find('=');
        if (eq == std::string::npos) {
            error("expected KEY=VALUE, found \"" + line + "\"");
            continue;
        }
        std::string key = Upper(Trim(line.substr(0, eq)));
        std::string value = Trim(line.substr(eq + 1));
        config->params[key] = value;
        auto address = [&](Ip4* out) {
            if (!ParseIp4(value, out)) error(key + ": not an IPv4 address: \"" + value + "\"");
        };
        auto number_in = [&](int low, int high, int* out) {
            char* end = nullptr;
            long n = std::strtol(value.c_str(), &end, 10);
            if (value.empty() || *end != '\0' || n < low || n > high) {
                error(key + ": expected a number from " + std::to_string(low) + " to " +
                      std::to_string(high) + ", found \"" + value + "\"");
                return false;
            }
            *out = static_cast<int>(n);
            return true;
        };
        if (key == "HOSTNAME") {
            config->hostname = value;
        } else if (key == "ETHER_IP") {
            address(&config->address);
        } else if (key == "ETHER_NETMASK") {
            address(&config->netmask);
        } else if (key == "IP_GATEWAY") {
            address(&config->gateway);
        } else if (key == "ESSID") {
            config->essid = value;
        } else if (key == "DNS_DEFDNAME") {
            config->domain = value;
        } else if (key == "APMODE") {
            number_in(0, 2, &config->ap_mode);
        } else if (key == "CHANNEL") {
            number_in(1, 14, &config->channel);
        } else if (key == "WEPENABLE") {
            int enable = 0;
            if (number_in(0, 1, &enable)) config->wep_enable = enable != 0;
        } else if (key == "WEPKEY") {
            config->wep_key = value;
        } else if (key.rfind("DNS_SERVER_", 0) == 0) {
            Ip4 server = 0;
            if (ParseIp4(value, &server)) {
                config->name_servers.push_back(server);
            } else {
                error(key + ": not an IPv4 address: \"" + value + "\"");
            }
        }
    }
}

void ParseHosts(const std::string& text, const std::string& file, NetConfig* config,
                std::vector<std::string>* errors) {
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        std::string address_text;
        if (!(words >> address_text)) continue;
        HostEntry entry;
        if (!ParseIp4(address_text, &entry.address)) {
            errors->push_back(file + ":" + std::to_string(number) +
                              ": error: not an IPv4 address: \"" + address_text + "\"");
            continue;
        }
        if (!(words >> entry.name)) {
            errors->push_back(file + ":" + std::to_string(number) + ": error: " + address_text +
                              " has no host name");
            continue;
        }
        for (std::string alias; words >> alias;) entry.aliases.push_back(alias);
        config->hosts.push_back(std::move(entry));
    }
}

NetConfig LoadNetConfig(const std::filesystem::path& ms_root, std::vector<std::string>* errors) {
    NetConfig config;
    aperios::MsPath ms(ms_root);
    auto wlan = ms.Resolve("/MS/OPEN-R/SYSTEM/CONF/WLANCONF.TXT");
    if (!wlan) wlan = ms.Resolve("/MS/OPEN-R/SYSTEM/CONF/WLANDFLT.TXT");
    if (wlan) ParseWlanConf(ReadAll(*wlan), wlan->string(), &config, errors);
    if (auto hosts = ms.Resolve("/MS/OPEN-R/SYSTEM/CONF/HOSTS")) {
        ParseHosts(ReadAll(*hosts), hosts->string(), &config, errors);
    }
    return config;
}

std::string NetConfig::RouteTo(Ip4 destination) const {
    if (auto it = routes.find(destination); it != routes.end()) return it->second;
    if ((destination >> 24) == 127) return Ip4Text(destination);
    if (destination == address) return bind_address;
    return default_route;
}

std::string NetConfig::Param(const std::string& key) const {
    std::string k = Upper(key);
    if (k == "ETHER_IP") return Ip4Text(address);
    if (k == "ETHER_NETMASK") return Ip4Text(netmask);
    if (k == "IP_GATEWAY") return Ip4Text(gateway);
    if (k == "HOSTNAME") return hostname;
    if (k == "ESSID") return essid;
    if (k == "DNS_DEFDNAME") return domain;
    if (auto it = params.find(k); it != params.end()) return it->second;
    return "";
}

const HostEntry* NetConfig::FindHost(const std::string& name) const {
    std::string wanted = Lower(name);
    for (const HostEntry& h : hosts) {
        if (Lower(h.name) == wanted) return &h;
        for (const std::string& alias : h.aliases) {
            if (Lower(alias) == wanted) return &h;
        }
    }
    return nullptr;
}

const HostEntry* NetConfig::FindHost(Ip4 host_address) const {
    for (const HostEntry& h : hosts) {
        if (h.address == host_address) return &h;
    }
    return nullptr;
}

}  // namespace openr::net
