// aibo-world: the world server. Parses its options and wires the server to a host; for now
// the host is the lock-step stand-in (bodies move as their legs report, the ball lies still)
// until the world library is plugged in behind the same WorldHost interface.
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include "world/lockstep_host.h"
#include "world/server.h"

namespace {

void Usage(std::ostream& out) {
    out << "usage: aibo-world [options]\n"
           "  --port N           TCP port to listen on (default 5210; 0 picks a free one)\n"
           "  --bind ADDRESS     address to listen on (default 127.0.0.1, loopback only;\n"
           "                     0.0.0.0 serves robots on other machines)\n"
           "  --late-ms N        drop a robot whose input for a tick is N ms late (default 2000)\n"
           "  --freeze-on-leave  leave a robot that goes away on the field, frozen, instead of\n"
           "                     taking it off\n"
           "  --seed N           seed handed to every robot in its Welcome (default 0)\n"
           "  --help             this text\n";
}

bool ParseNumber(const std::string& text, unsigned long long max, unsigned long long& value) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
    errno = 0;
    value = std::strtoull(text.c_str(), nullptr, 10);
    return errno == 0 && value <= max;
}

}  // namespace

int main(int argc, char** argv) {
    world::ServerOptions server_options;
    world::LockstepOptions host_options;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= argc) {
                std::cerr << "aibo-world: " << arg << " needs a value\n";
                return false;
            }
            out = argv[++i];
            return true;
        };
        std::string text;
        unsigned long long number = 0;
        if (arg == "--help" || arg == "-h") {
            Usage(std::cout);
            return 0;
        } else if (arg == "--port") {
            if (!value(text) || !ParseNumber(text, 65535, number)) {
                std::cerr << "aibo-world: --port needs a number from 0 to 65535\n";
                return 2;
            }
            server_options.port = static_cast<uint16_t>(number);
        } else if (arg == "--bind") {
            if (!value(server_options.bind_address)) return 2;
        } else if (arg == "--late-ms") {
            if (!value(text) || !ParseNumber(text, 3600000, number) || number == 0) {
                std::cerr << "aibo-world: --late-ms needs a number of milliseconds from 1\n";
                return 2;
            }
            host_options.late_bound = std::chrono::milliseconds(number);
        } else if (arg == "--freeze-on-leave") {
            host_options.freeze_on_leave = true;
        } else if (arg == "--seed") {
            if (!value(text) || !ParseNumber(text, ~0ull, number)) {
                std::cerr << "aibo-world: --seed needs a number\n";
                return 2;
            }
            host_options.seed = number;
        } else {
            std::cerr << "aibo-world: unknown option " << arg << "\n";
            Usage(std::cerr);
            return 2;
        }
    }

    boost::asio::io_context io;
    world::LockstepHost host(host_options);
    try {
        world::Server server(io, server_options, host);
        std::cerr << "aibo-world: listening on " << server_options.bind_address << ":"
                  << server.Port() << "\n";
        boost::asio::signal_set signals(io, SIGINT, SIGTERM);
        signals.async_wait([&](const boost::system::error_code&, int) {
            std::cerr << "aibo-world: stopping\n";
            server.Stop();
            io.stop();
        });
        io.run();
    } catch (const boost::system::system_error& error) {
        std::cerr << "aibo-world: cannot listen on " << server_options.bind_address << ":"
                  << server_options.port << ": " << error.code().message() << "\n";
        return 1;
    }
    return 0;
}
