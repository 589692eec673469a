#include "world/match.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <climits>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "aperios/config.h"
#include "world/field.h"
#include "world/protocol.h"
#include "world/step.h"

namespace world {
namespace {

std::vector<std::string> Words(const std::string& line) {
    std::vector<std::string> words;
    std::istringstream in(line);
    for (std::string w; in >> w;) words.push_back(w);
    return words;
}

std::string StripComment(const std::string& line) {
    auto hash = line.find('#');
    return hash == std::string::npos ? line : line.substr(0, hash);
}

bool ParseDouble(const std::string& text, double* value) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(text.c_str(), &end);
    if (errno != 0 || *end != '\0' || !std::isfinite(v)) return false;
    *value = v;
    return true;
}

bool ParseInteger(const std::string& text, long long low, long long high, long long* value) {
    if (text.empty()) return false;
    char* end = nullptr;
    errno = 0;
    long long v = std::strtoll(text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || v < low || v > high) return false;
    *value = v;
    return true;
}

std::string Hint(const std::string& wanted, const std::vector<std::string>& known) {
    std::string close = aperios::ClosestName(wanted, known);
    return close.empty() ? "" : " (did you mean '" + close + "'?)";
}

bool ValidName(const std::string& name) {
    if (name.empty() || name.size() > 32) return false;
    for (char c : name) {
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '-' || c == '_';
        if (!ok) return false;
    }
    return true;
}

// Splits "key=value" words; the error names the word.
bool SplitPairs(const std::vector<std::string>& words, std::vector<std::string>* keys,
                std::vector<std::string>* values, std::string* error) {
    for (size_t i = 1; i < words.size(); ++i) {
        auto eq = words[i].find('=');
        if (eq == std::string::npos || eq == 0) {
            *error = "expected key=value, got '" + words[i] + "'";
            return false;
        }
        keys->push_back(words[i].substr(0, eq));
        values->push_back(words[i].substr(eq + 1));
    }
    return true;
}

std::string ParseWorld(const std::vector<std::string>& keys, const std::vector<std::string>& values,
                       MatchWorld* w) {
    static const std::vector<std::string> KNOWN = {"seed",   "realtime", "duration", "port",
                                                   "record", "field",    "quantum"};
    std::set<std::string> seen;
    for (size_t i = 0; i < keys.size(); ++i) {
        const std::string& k = keys[i];
        const std::string& v = values[i];
        if (!seen.insert(k).second) return "world: " + k + " given twice";
        long long n = 0;
        if (k == "seed") {
            if (v.empty() || v[0] == '-' || !ParseInteger(v, 0, LLONG_MAX, &n))
                return "world: seed must be a whole number from 0, got '" + v + "'";
            w->seed = static_cast<std::uint64_t>(n);
        } else if (k == "realtime") {
            if (v == "yes")
                w->realtime = true;
            else if (v == "no")
                w->realtime = false;
            else
                return "world: realtime must be yes or no, got '" + v + "'";
        } else if (k == "duration") {
            double d = 0.0;
            if (!ParseDouble(v, &d) || d <= 0.0 || d > 3600.0)
                return "world: duration must be seconds above 0 and up to 3600, got '" + v + "'";
            w->duration_s = d;
        } else if (k == "port") {
            if (!ParseInteger(v, 0, 65535, &n))
                return "world: port must be a number from 0 to 65535, got '" + v + "'";
            w->port = static_cast<int>(n);
        } else if (k == "record") {
            if (v.empty()) return "world: record needs a file path";
            w->record = v;
        } else if (k == "field") {
            if (v.empty()) return "world: field needs the path of a .world file";
            w->field = v;
        } else if (k == "quantum") {
            if (!ParseInteger(v, 1, MAX_QUANTUM, &n))
                return "world: quantum must be a number of ticks from 1 to " +
                       std::to_string(MAX_QUANTUM) + ", got '" + v + "'";
            w->quantum = static_cast<std::uint32_t>(n);
        } else {
            return "world: unknown key '" + k + "'" + Hint(k, KNOWN);
        }
    }
    if (w->realtime && w->quantum > 1) return "world: quantum is for lock-step (realtime=no)";
    return "";
}

std::string ParseRobot(const std::vector<std::string>& keys, const std::vector<std::string>& values,
                       MatchRobot* r) {
    static const std::vector<std::string> KNOWN = {
        "name", "team", "ms", "start", "ip", "net_port_offset", "cpu"};
    std::set<std::string> seen;
    for (size_t i = 0; i < keys.size(); ++i) {
        const std::string& k = keys[i];
        const std::string& v = values[i];
        if (!seen.insert(k).second) return "robot: " + k + " given twice";
        if (k == "name") {
            if (!ValidName(v))
                return "robot: name must be 1 to 32 letters, digits, '-' or '_', got '" + v + "'";
            r->name = v;
        } else if (k == "team") {
            if (v != "red" && v != "blue")
                return "robot: team must be red or blue, got '" + v + "'";
            r->team = v;
        } else if (k == "ms") {
            if (v.empty()) return "robot: ms needs the path of a memory-stick tree";
            r->ms = v;
        } else if (k == "ip") {
            unsigned a, b, c, d;
            char rest;
            if (std::sscanf(v.c_str(), "%u.%u.%u.%u%c", &a, &b, &c, &d, &rest) != 4 || a > 255 ||
                b > 255 || c > 255 || d > 255)
                return "robot: ip must be an IPv4 address A.B.C.D, got '" + v + "'";
            r->ip = v;
        } else if (k == "net_port_offset") {
            double offset = 0;
            if (!ParseDouble(v, &offset) || offset != static_cast<int>(offset) || offset < 0 ||
                offset > 60000)
                return "robot: net_port_offset must be a whole number from 0 to 60000, got '" +
                       v + "'";
            r->net_port_offset = static_cast<int>(offset);
        } else if (k == "cpu") {
            // aibo-robot --cpu (docs/cpu.md); fixed, the default, passes nothing.
            if (v != "ers210" && v != "ers210a" && v != "host" && v != "fixed")
                return "robot: cpu must be ers210, ers210a, host or fixed, got '" + v + "'";
            if (v != "fixed") r->cpu = v;
        } else if (k == "start") {
            std::vector<std::string> parts;
            std::string part;
            std::istringstream in(v);
            while (std::getline(in, part, ',')) parts.push_back(part);
            if (parts.size() != 3 || !ParseDouble(parts[0], &r->x_mm) ||
                !ParseDouble(parts[1], &r->y_mm) || !ParseDouble(parts[2], &r->heading_deg))
                return "robot: start must be X,Y,DEG (mm, mm, degrees), got '" + v + "'";
            // The world refuses a start inside a wall or off the field; say so before the
            // match starts (aibo-match --check), on the file's line.
            const FieldSpec field = DefaultField2004();
            if (std::optional<std::string> bad =
                    RobotPlacementError(field, BuildGeometry(field), r->x_mm, r->y_mm,
                                        r->heading_deg * 3.14159265358979323846 / 180.0))
                return "robot: start " + v + " is refused: " + *bad;
        } else {
            return "robot: unknown key '" + k + "'" + Hint(k, KNOWN);
        }
    }
    for (const char* needed : {"name", "team", "ms", "start"}) {
        if (!seen.count(needed))
            return "robot " + (r->name.empty() ? std::string() : r->name + " ") + "needs " +
                   needed + "=";
    }
    return "";
}

std::string FormatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

MatchParse ParseMatch(const std::string& text, const std::string& file) {
    MatchParse result;
    MatchSpec spec;
    spec.file = file;
    std::istringstream in(text);
    std::string raw;
    int line_no = 0;
    auto fail = [&](int line, const std::string& what) {
        result.error = file + ":" + std::to_string(line) + ": " + what;
        return result;
    };
    std::map<std::string, int> names;
    while (std::getline(in, raw)) {
        ++line_no;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        std::vector<std::string> words = Words(StripComment(raw));
        if (words.empty()) continue;
        std::vector<std::string> keys, values;
        std::string error;
        if (words[0] != "world" && words[0] != "robot")
            return fail(line_no, "unknown record '" + words[0] + "'" +
                                     Hint(words[0], {"world", "robot"}) +
                                     "; expected world or robot");
        if (!SplitPairs(words, &keys, &values, &error)) return fail(line_no, error);
        if (words[0] == "world") {
            if (spec.world.line != 0)
                return fail(line_no, "a second world line (the first is line " +
                                         std::to_string(spec.world.line) + ")");
            error = ParseWorld(keys, values, &spec.world);
            if (!error.empty()) return fail(line_no, error);
            spec.world.line = line_no;
        } else {
            MatchRobot robot;
            robot.line = line_no;
            const int index = static_cast<int>(spec.robots.size());
            robot.net_port_offset = 1000 + 100 * index;
            error = ParseRobot(keys, values, &robot);
            // Each team its own subnet, as the league had it: red 10.0.1.x, blue 10.0.2.x.
            if (robot.ip.empty()) {
                robot.ip = (robot.team == "blue" ? "10.0.2." : "10.0.1.") +
                           std::to_string(101 + index);
            }
            if (!error.empty()) return fail(line_no, error);
            auto [at, fresh] = names.emplace(robot.name, line_no);
            if (!fresh)
                return fail(line_no, "robot name " + robot.name + " is taken (line " +
                                         std::to_string(at->second) + ")");
            spec.robots.push_back(robot);
        }
    }
    if (spec.robots.empty()) return fail(line_no == 0 ? 1 : line_no, "no robot lines");
    result.spec = spec;
    return result;
}

MatchParse LoadMatch(const std::filesystem::path& path) {
    std::optional<std::string> text = aperios::ReadTextFile(path);
    if (!text) {
        MatchParse r;
        r.error = path.string() + ": cannot read the match file";
        return r;
    }
    return ParseMatch(*text, path.string());
}

std::string CheckMatchTrees(const MatchSpec& spec) {
    for (const MatchRobot& r : spec.robots) {
        std::error_code ec;
        auto cfg = std::filesystem::path(r.ms) / "OPEN-R/MW/CONF/OBJECT.CFG";
        if (!std::filesystem::is_regular_file(cfg, ec))
            return spec.file + ":" + std::to_string(r.line) + ": robot " + r.name +
                   ": no memory-stick tree at " + r.ms + " (no OPEN-R/MW/CONF/OBJECT.CFG)";
    }
    return "";
}

SummaryParse ParseSummary(const std::string& text, const std::string& file) {
    SummaryParse result;
    MatchSummary s;
    bool have_virtual = false;
    std::istringstream in(text);
    std::string raw;
    int line_no = 0;
    auto fail = [&](const std::string& what) {
        result.error = file + ":" + std::to_string(line_no) + ": " + what;
        return result;
    };
    while (std::getline(in, raw)) {
        ++line_no;
        std::vector<std::string> w = Words(StripComment(raw));
        if (w.empty()) continue;
        long long n = 0;
        if (w[0] == "ticks") {
            if (w.size() != 2 || !ParseInteger(w[1], 0, LLONG_MAX, &n))
                return fail("expected 'ticks N'");
            s.ticks = n;
        } else if (w[0] == "virtual_s") {
            if (w.size() != 2 || !ParseDouble(w[1], &s.virtual_s) || s.virtual_s < 0)
                return fail("expected 'virtual_s SECONDS'");
            have_virtual = true;
        } else if (w[0] == "score") {
            long long red = 0, blue = 0;
            if (w.size() != 5 || w[1] != "red" || w[3] != "blue" ||
                !ParseInteger(w[2], 0, 1000000, &red) || !ParseInteger(w[4], 0, 1000000, &blue))
                return fail("expected 'score red A blue B'");
            s.red = static_cast<int>(red);
            s.blue = static_cast<int>(blue);
        } else if (w[0] == "goal") {
            GoalRecord g;
            if (w.size() != 3 || !ParseDouble(w[1], &g.time_s) || (w[2] != "red" && w[2] != "blue"))
                return fail("expected 'goal TIME_S red|blue'");
            g.team = w[2];
            s.goals.push_back(g);
        } else if (w[0] == "robot") {
            RobotSummary r;
            if (w.size() != 6 || w[2] != "touches" || w[4] != "distance_mm" ||
                !ParseInteger(w[3], 0, 1000000000, &n) || !ParseDouble(w[5], &r.distance_mm))
                return fail("expected 'robot NAME touches N distance_mm D'");
            r.name = w[1];
            r.touches = static_cast<int>(n);
            s.robots.push_back(r);
        } else if (w[0] == "radio") {
            long long sent = 0, received = 0, lost = 0;
            if (w.size() != 8 || w[2] != "sent" || w[4] != "received" || w[6] != "lost" ||
                !ParseInteger(w[3], 0, LLONG_MAX, &sent) ||
                !ParseInteger(w[5], 0, LLONG_MAX, &received) ||
                !ParseInteger(w[7], 0, LLONG_MAX, &lost))
                return fail("expected 'radio NAME sent N received M lost K'");
            for (RobotSummary& r : s.robots) {
                if (r.name != w[1]) continue;
                r.radio_sent = sent;
                r.radio_received = received;
                r.radio_lost = lost;
            }
        } else if (w[0] == "cpu") {
            CpuSummaryLine line;
            static const char* const KEYS[] = {"handlers", "cpu_percent", "p50_us",  "p90_us",
                                               "p99_us",   "max_us",      "skipped", "underruns"};
            long long* integers[] = {&line.handlers, nullptr,      &line.p50_us,  &line.p90_us,
                                     &line.p99_us,   &line.max_us, &line.skipped, &line.underruns};
            bool ok = w.size() == 3 + 2 * 8;
            for (size_t k = 0; ok && k < 8; ++k) {
                const std::string& value = w[4 + 2 * k];
                ok = w[3 + 2 * k] == KEYS[k] &&
                     (integers[k] ? ParseInteger(value, 0, LLONG_MAX, integers[k])
                                  : ParseDouble(value, &line.cpu_percent) && line.cpu_percent >= 0);
            }
            if (!ok)
                return fail(
                    "expected 'cpu NAME OBJECT handlers H cpu_percent P p50_us A p90_us B "
                    "p99_us C max_us D skipped K underruns U'");
            line.object = w[2];
            for (RobotSummary& r : s.robots) {
                if (r.name == w[1]) r.cpu.push_back(line);
            }
        }
    }
    if (!have_virtual) s.virtual_s = s.ticks * 0.008;
    result.summary = s;
    return result;
}

std::string WriteSummaryText(const MatchSummary& s) {
    std::ostringstream out;
    out << "# aibo-world match summary (format: world/match.h)\n";
    out << "ticks " << s.ticks << "\n";
    out << "virtual_s " << FormatNumber(s.virtual_s) << "\n";
    out << "score red " << s.red << " blue " << s.blue << "\n";
    for (const GoalRecord& g : s.goals)
        out << "goal " << FormatNumber(g.time_s) << " " << g.team << "\n";
    for (const RobotSummary& r : s.robots)
        out << "robot " << r.name << " touches " << r.touches << " distance_mm "
            << FormatNumber(r.distance_mm) << "\n";
    for (const RobotSummary& r : s.robots) {
        if (r.radio_sent + r.radio_received + r.radio_lost == 0) continue;
        out << "radio " << r.name << " sent " << r.radio_sent << " received " << r.radio_received
            << " lost " << r.radio_lost << "\n";
    }
    for (const RobotSummary& r : s.robots) {
        for (const CpuSummaryLine& c : r.cpu) {
            out << "cpu " << r.name << " " << c.object << " handlers " << c.handlers
                << " cpu_percent " << FormatNumber(c.cpu_percent) << " p50_us " << c.p50_us
                << " p90_us " << c.p90_us << " p99_us " << c.p99_us << " max_us " << c.max_us
                << " skipped " << c.skipped << " underruns " << c.underruns << "\n";
        }
    }
    return out.str();
}

std::vector<std::string> WorldArguments(const MatchSpec& spec, const std::string& summary_file) {
    const MatchWorld& world = spec.world;
    std::vector<std::string> args = {"--port", std::to_string(world.port), "--seed",
                                     std::to_string(world.seed)};
    if (world.realtime) args.push_back("--realtime");
    if (world.quantum > 1) args.insert(args.end(), {"--quantum", std::to_string(world.quantum)});
    args.insert(args.end(),
                {"--duration", FormatNumber(world.duration_s), "--summary", summary_file});
    if (!world.record.empty()) args.insert(args.end(), {"--record", world.record});
    if (!world.field.empty()) args.insert(args.end(), {"--field", world.field});
    args.insert(args.end(), {"--wait-for", std::to_string(spec.robots.size())});
    // Robot k of the file is robot k of the world, whichever process joins first.
    std::string slots;
    for (const MatchRobot& r : spec.robots) slots += (slots.empty() ? "" : ",") + r.name;
    if (!slots.empty()) args.insert(args.end(), {"--slots", slots});
    for (const MatchRobot& r : spec.robots) {
        args.insert(args.end(),
                    {"--place", r.name + "=" + FormatNumber(r.x_mm) + "," + FormatNumber(r.y_mm) +
                                    "," + FormatNumber(r.heading_deg)});
    }
    return args;
}

std::vector<std::string> RobotArguments(const MatchRobot& robot, const std::string& world_address,
                                        double duration_s) {
    std::vector<std::string> args = {robot.ms,   "--world",    world_address,
                                     "--name",   robot.name, "--team",     robot.team,
                                     "--duration", FormatNumber(duration_s)};
    if (!robot.ip.empty()) args.insert(args.end(), {"--net-ip", robot.ip});
    if (robot.net_port_offset != 0) {
        args.insert(args.end(), {"--net-port-offset", std::to_string(robot.net_port_offset)});
    }
    if (!robot.cpu.empty()) args.insert(args.end(), {"--cpu", robot.cpu});
    return args;
}

std::string ListeningAddress(const std::string& line) {
    const std::string KEY = "listening on ";
    auto at = line.find(KEY);
    if (at == std::string::npos) return "";
    std::string rest = line.substr(at + KEY.size());
    auto end = rest.find_first_of(" \t\r\n");
    if (end != std::string::npos) rest = rest.substr(0, end);
    auto colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) return "";
    long long port = 0;
    if (!ParseInteger(rest.substr(colon + 1), 1, 65535, &port)) return "";
    return rest;
}

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Starts bin with args in process group pgid (0: a new group led by the
// child), stdout to a pipe (when pipe_out is given) or the log, stderr to
// the log. Returns the pid, or -1 with the reason in error.
pid_t Spawn(const std::string& bin, const std::vector<std::string>& args, pid_t pgid,
            const std::filesystem::path& log, int* pipe_out, std::string* error) {
    int fds[2] = {-1, -1};
    if (pipe_out && pipe(fds) != 0) {
        *error = std::string("pipe: ") + std::strerror(errno);
        return -1;
    }
    int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) {
        *error = "cannot write " + log.string() + ": " + std::strerror(errno);
        if (pipe_out) {
            close(fds[0]);
            close(fds[1]);
        }
        return -1;
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(bin.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = fork();
    if (pid < 0) {
        *error = std::string("fork: ") + std::strerror(errno);
        close(log_fd);
        if (pipe_out) {
            close(fds[0]);
            close(fds[1]);
        }
        return -1;
    }
    if (pid == 0) {
        setpgid(0, pgid);
        dup2(pipe_out ? fds[1] : log_fd, STDOUT_FILENO);
        dup2(log_fd, STDERR_FILENO);
        int null_fd = open("/dev/null", O_RDONLY);
        if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
        execv(bin.c_str(), argv.data());
        std::fprintf(stderr, "aibo-match: cannot run %s: %s\n", bin.c_str(), std::strerror(errno));
        _exit(127);
    }
    // Set from both sides, so the group exists whichever runs first.
    setpgid(pid, pgid == 0 ? pid : pgid);
    close(log_fd);
    if (pipe_out) {
        close(fds[1]);
        fcntl(fds[0], F_SETFL, O_NONBLOCK);
        fcntl(fds[0], F_SETFD, FD_CLOEXEC);
        *pipe_out = fds[0];
    }
    return pid;
}

std::string DescribeStatus(int status) {
    if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) {
        int sig = WTERMSIG(status);
        const char* name = strsignal(sig);
        return "killed by signal " + std::to_string(sig) +
               (name ? std::string(" (") + name + ")" : "");
    }
    return "ended";
}

// Lines read from the world's stdout, copied to its log as they come.
class LineReader {
public:
    LineReader(int fd, const std::filesystem::path& log) : m_fd(fd), m_log(log, std::ios::app) {}
    ~LineReader() {
        if (m_fd >= 0) close(m_fd);
    }
    // Waits up to timeout_ms for data; appends complete lines. False at EOF.
    bool Read(int timeout_ms, std::vector<std::string>* lines) {
        if (m_fd < 0) return false;
        pollfd p{m_fd, POLLIN, 0};
        int n = poll(&p, 1, timeout_ms);
        if (n <= 0) return true;
        char buf[4096];
        ssize_t got = read(m_fd, buf, sizeof(buf));
        if (got == 0) {
            if (!m_partial.empty()) lines->push_back(m_partial);
            m_partial.clear();
            close(m_fd);
            m_fd = -1;
            return false;
        }
        if (got < 0) return errno == EAGAIN || errno == EINTR;
        m_log.write(buf, got);
        m_log.flush();
        m_partial.append(buf, static_cast<size_t>(got));
        for (auto nl = m_partial.find('\n'); nl != std::string::npos; nl = m_partial.find('\n')) {
            lines->push_back(m_partial.substr(0, nl));
            m_partial.erase(0, nl + 1);
        }
        return true;
    }

private:
    int m_fd;
    std::ofstream m_log;
    std::string m_partial;
};

volatile sig_atomic_t g_interrupted = 0;

// The CPU time (user + system, s) of each child the launcher has reaped, for the summary.
std::map<pid_t, double> g_cpu_s;

// waitpid that keeps the CPU time of the child it reaps.
pid_t Wait(pid_t pid, int* status, int flags) {
    struct rusage usage {};
    const pid_t done = wait4(pid, status, flags, &usage);
    if (done > 0) {
        g_cpu_s[done] = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
    }
    return done;
}

void OnInterrupt(int) { g_interrupted = 1; }

// How long a child has between SIGTERM and SIGKILL: a world or robot stuck in a handler
// that never returns must not hang the launcher.
constexpr double STOP_GRACE_S = 5.0;

// Sends SIGTERM, waits up to STOP_GRACE_S for the child to end, then SIGKILL; reports the
// kill on err. Returns the child's wait status.
int StopChild(pid_t pid, const std::string& what, std::ostream& err) {
    kill(pid, SIGTERM);
    int status = 0;
    const Clock::time_point asked = Clock::now();
    while (SecondsSince(asked) < STOP_GRACE_S) {
        const pid_t done = Wait(pid, &status, WNOHANG);
        if (done == pid || (done < 0 && errno != EINTR)) return status;
        usleep(20000);
    }
    err << "aibo-match: " << what << " (pid " << pid << ") did not stop within " << STOP_GRACE_S
        << " s of SIGTERM; killing it (SIGKILL)\n";
    kill(pid, SIGKILL);
    while (Wait(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

struct Child {
    std::string name;
    pid_t pid = -1;
    bool alive = false;
    std::string end;
};

}  // namespace

int RunMatch(const MatchSpec& spec, const LaunchOptions& options, std::ostream& out,
             std::ostream& err) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    if (ec) {
        err << "aibo-match: cannot make " << options.out_dir.string() << ": " << ec.message()
            << "\n";
        return 1;
    }
    if (!spec.world.record.empty()) {
        fs::path parent = fs::path(spec.world.record).parent_path();
        if (!parent.empty()) fs::create_directories(parent, ec);
    }
    const fs::path summary_file = options.out_dir / "summary.txt";
    fs::remove(summary_file, ec);
    const fs::path world_log = options.out_dir / "world.log";
    const double wall_limit =
        options.wall_timeout_s > 0.0 ? options.wall_timeout_s : 60.0 + 20.0 * spec.world.duration_s;

    // The children run in a process group of their own, out of reach of the
    // terminal's Ctrl-C: an interrupted launcher stops them itself. A pipe
    // closed by a dying world must not kill it.
    signal(SIGPIPE, SIG_IGN);
    // Progress is for someone watching, through a pipe too (a CI log, tee): each line goes
    // out when written, not when a buffer fills at the end.
    out << std::unitbuf;
    err << std::unitbuf;
    g_interrupted = 0;
    signal(SIGINT, OnInterrupt);
    signal(SIGTERM, OnInterrupt);
    const Clock::time_point start = Clock::now();
    std::string error;
    int world_out = -1;
    std::vector<std::string> world_args = WorldArguments(spec, summary_file.string());
    pid_t world_pid = Spawn(options.world_bin, world_args, 0, world_log, &world_out, &error);
    if (world_pid < 0) {
        err << "aibo-match: cannot start the world: " << error << "\n";
        return 1;
    }
    const pid_t group = world_pid;
    out << "aibo-match: world started (pid " << world_pid << "), log in " << world_log.string()
        << "\n";
    LineReader reader(world_out, world_log);
    std::vector<Child> robots;
    int world_status = 0;
    bool world_alive = true;
    auto stop_all = [&](int sig) { kill(-group, sig); };
    auto reap = [&]() {
        int status = 0;
        if (world_alive && Wait(world_pid, &status, WNOHANG) == world_pid) {
            world_alive = false;
            world_status = status;
        }
        for (Child& c : robots) {
            if (c.alive && Wait(c.pid, &status, WNOHANG) == c.pid) {
                c.alive = false;
                c.end = DescribeStatus(status);
                if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
                    out << "aibo-match: robot " << c.name << " stopped: " << c.end << " (log "
                        << (options.out_dir / (c.name + ".log")).string()
                        << "); the match goes on\n";
            }
        }
    };

    // The world's address, from its first words on stdout.
    std::string address;
    std::string progress;  // the world's latest "tick ..." line
    bool open = true;
    while (address.empty()) {
        std::vector<std::string> lines;
        open = reader.Read(100, &lines);
        for (const std::string& l : lines) {
            if (address.empty())
                address = ListeningAddress(l);
            else if (l.rfind("tick ", 0) == 0)
                progress = l;
        }
        reap();
        if (!address.empty()) break;
        // Its stdout closed: it is ending; give it a moment to be reaped.
        for (int i = 0; i < 40 && !open && world_alive; ++i) {
            usleep(50000);
            reap();
        }
        if (!world_alive || !open || SecondsSince(start) > options.ready_timeout_s) {
            err << "aibo-match: the world did not say \"listening on HOST:PORT\" "
                << (world_alive ? "in time"
                                : "before it ended (" + DescribeStatus(world_status) + ")")
                << "; see " << world_log.string() << "\n";
            stop_all(SIGTERM);
            if (world_alive) world_status = StopChild(world_pid, "the world", err);
            return 1;
        }
    }
    // Robots reach the world on loopback whatever address it listens on.
    std::string port = address.substr(address.rfind(':') + 1);
    std::string robot_address = "127.0.0.1:" + port;
    out << "aibo-match: world listening on " << address << "\n";
    for (const MatchRobot& r : spec.robots) {
        Child c;
        c.name = r.name;
        fs::path log = options.out_dir / (r.name + ".log");
        c.pid = Spawn(
            options.robot_bin,  // Robots outlast the world by 2 s: the world ends the match, and
            // each robot then ends on its goodbye rather than racing it.
            RobotArguments(r, robot_address, spec.world.duration_s + 2.0), group, log, nullptr,
            &error);
        if (c.pid < 0) {
            out << "aibo-match: robot " << r.name << " did not start: " << error
                << "; the match goes on\n";
            c.end = "not started";
        } else {
            c.alive = true;
            out << "aibo-match: robot " << r.name << " (" << r.team << ") started, log in "
                << log.string() << "\n";
            out << "aibo-match: net: " << r.name << " is " << (r.ip.empty() ? "-" : r.ip)
                << " on the radio; its port P is host port P + " << r.net_port_offset << "\n";
        }
        robots.push_back(c);
    }

    // Until the world ends: a progress line a second.
    double next_report = 1.0;
    bool timed_out = false;
    while (world_alive) {
        std::vector<std::string> lines;
        if (open) {
            open = reader.Read(100, &lines);
        } else {
            usleep(100000);
        }
        for (const std::string& l : lines) {
            if (l.rfind("tick ", 0) == 0) progress = l;
        }
        reap();
        double wall = SecondsSince(start);
        if (wall >= next_report && world_alive) {
            int alive = 0;
            for (const Child& c : robots) alive += c.alive ? 1 : 0;
            out << "aibo-match: " << std::fixed << std::setprecision(0) << wall
                << " s wall: " << (progress.empty() ? std::string("no tick yet") : progress)
                << ", robots alive " << alive << "/" << robots.size() << "\n";
            out.unsetf(std::ios::floatfield);
            next_report += 1.0;
        }
        if (g_interrupted && world_alive) {
            err << "aibo-match: interrupted; stopping the match\n";
            timed_out = true;
            world_status = StopChild(world_pid, "the world", err);
            world_alive = false;
        }
        // A world still waiting for its robots waits for ever once every one has ended.
        bool any_alive = false;
        for (const Child& c : robots) any_alive = any_alive || c.alive;
        if (!any_alive && progress.empty() && world_alive && !robots.empty()) {
            err << "aibo-match: every robot ended before the match began (see their logs in "
                << options.out_dir.string() << "); stopping the world\n";
            world_status = StopChild(world_pid, "the world", err);
            world_alive = false;
        }
        if (wall > wall_limit && world_alive) {
            err << "aibo-match: the match ran past " << wall_limit
                << " s of wall time; stopping it\n";
            timed_out = true;
            world_status = StopChild(world_pid, "the world", err);
            world_alive = false;
        }
    }
    const double wall_s = SecondsSince(start);
    // The robots end with the world (their duration, or its goodbye); give
    // them a moment, then stop those left.
    while (SecondsSince(start) < wall_s + 3.0) {
        reap();
        bool any = false;
        for (const Child& c : robots) any = any || c.alive;
        if (!any) break;
        usleep(50000);
    }
    stop_all(SIGTERM);
    for (Child& c : robots) {
        if (!c.alive) continue;
        StopChild(c.pid, "robot " + c.name, err);
        c.alive = false;
        c.end = "stopped by aibo-match";
    }

    out << "aibo-match: world ended: " << DescribeStatus(world_status) << "\n";
    if (timed_out) return 1;
    std::optional<std::string> text = aperios::ReadTextFile(summary_file);
    if (!text) {
        err << "aibo-match: the world wrote no summary (" << summary_file.string() << "); see "
            << world_log.string() << "\n";
        return 1;
    }
    SummaryParse parsed = ParseSummary(*text, summary_file.string());
    if (!parsed.summary) {
        err << "aibo-match: " << parsed.error << "\n";
        return 1;
    }
    const MatchSummary& s = *parsed.summary;
    std::ostringstream o;
    o << std::fixed << std::setprecision(1);
    o << "\nMatch summary (" << spec.file << ")\n";
    o << "  score: red " << s.red << ", blue " << s.blue << "\n";
    if (spec.world.quantum > 1) {
        o << "  sync quantum: " << spec.world.quantum << " ticks (" << spec.world.quantum * 8
          << " ms between exchanges)\n";
    }
    for (const GoalRecord& g : s.goals)
        o << "  goal for " << g.team << " at " << g.time_s << " s\n";
    o << "  " << s.ticks << " ticks, " << s.virtual_s << " s of virtual time in " << wall_s
      << " s of wall time: real-time factor " << std::setprecision(2)
      << (wall_s > 0 ? s.virtual_s / wall_s : 0.0) << std::setprecision(1) << "\n";
    // Where the cores went: every process's user + system time over the match's wall time.
    double robots_cpu = 0.0;
    for (const Child& c : robots) {
        if (auto it = g_cpu_s.find(c.pid); it != g_cpu_s.end()) robots_cpu += it->second;
    }
    const double world_cpu = g_cpu_s.count(world_pid) ? g_cpu_s[world_pid] : 0.0;
    o << "  cpu: " << std::setprecision(2) << world_cpu + robots_cpu
      << " s user + system (world " << world_cpu << " s, robots " << robots_cpu << " s) over "
      << wall_s << " s of wall time: " << (wall_s > 0 ? (world_cpu + robots_cpu) / wall_s : 0.0)
      << " cores busy" << std::setprecision(1) << "\n";
    for (const MatchRobot& r : spec.robots) {
        const RobotSummary* found = nullptr;
        for (const RobotSummary& rs : s.robots)
            if (rs.name == r.name) found = &rs;
        std::string end;
        for (const Child& c : robots)
            if (c.name == r.name) end = c.end;
        o << "  " << std::left << std::setw(8) << r.name << std::right << " " << std::setw(4)
          << r.team;
        if (found) {
            o << "  touches " << found->touches << ", walked " << found->distance_mm << " mm";
            if (found->radio_sent + found->radio_received + found->radio_lost > 0) {
                o << ", radio sent " << found->radio_sent << " received " << found->radio_received
                  << " lost " << found->radio_lost;
            }
        }
        else
            o << "  (not in the summary)";
        o << "; process: " << end;
        for (const Child& c : robots) {
            if (c.name == r.name && g_cpu_s.count(c.pid)) {
                o << ", cpu " << std::setprecision(2) << g_cpu_s[c.pid] << " s"
                  << std::setprecision(1);
            }
        }
        o << "\n";
        if (found && !found->cpu.empty()) {
            // Its robot's CPU report (cpu=), as aibo-robot prints it at the end of a run.
            o << "    " << std::left << std::setw(22) << "object" << std::right << std::setw(9)
              << "handlers" << std::setw(8) << "cpu%" << std::setw(10) << "p50_us" << std::setw(10)
              << "p90_us" << std::setw(10) << "p99_us" << std::setw(10) << "max_us" << std::setw(9)
              << "skipped" << std::setw(10) << "underruns"
              << "\n";
            for (const CpuSummaryLine& c : found->cpu) {
                o << "    " << std::left << std::setw(22) << c.object << std::right << std::setw(9)
                  << c.handlers << std::setw(7) << c.cpu_percent << "%" << std::setw(10) << c.p50_us
                  << std::setw(10) << c.p90_us << std::setw(10) << c.p99_us << std::setw(10)
                  << c.max_us << std::setw(9) << c.skipped << std::setw(10) << c.underruns << "\n";
            }
        }
    }
    if (!spec.world.record.empty()) {
        o << "  recording: " << spec.world.record << " (watch it: aibo-world --replay "
          << spec.world.record << ")\n";
    }
    o << "  logs: " << options.out_dir.string() << "\n";
    out << o.str();
    bool ok = WIFEXITED(world_status) && WEXITSTATUS(world_status) == 0;
    if (!ok) err << "aibo-match: the world did not exit cleanly\n";
    return ok ? 0 : 1;
}

}  // namespace world
