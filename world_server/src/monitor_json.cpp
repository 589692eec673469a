// The monitor's JSON reader and writer (monitor.h): a recursive-descent parser of standard
// JSON and the snapshot writer. The messages are small and flat, so clarity wins over speed.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "world/monitor.h"

namespace world {

namespace {

// Deep enough for any message of ours; a deeper text is refused, not a stack overflow.
constexpr int MAX_DEPTH = 32;

class Parser {
public:
    Parser(std::string_view text, std::string* error) : m_text(text), m_error(error) {}

    std::optional<JsonValue> Document() {
        JsonValue value;
        SkipSpace();
        if (!Value(value, 0)) return std::nullopt;
        SkipSpace();
        if (m_pos != m_text.size()) {
            Fail("unexpected text after the value");
            return std::nullopt;
        }
        return value;
    }

private:
    // Records the first error; false, for `return Fail(...)` in the parsing functions.
    bool Fail(const std::string& message) {
        if (m_error) *m_error = "at byte " + std::to_string(m_pos) + ": " + message;
        return false;
    }

    void SkipSpace() {
        while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' ||
                                         m_text[m_pos] == '\n' || m_text[m_pos] == '\r')) {
            ++m_pos;
        }
    }

    bool Literal(std::string_view word) {
        if (m_text.substr(m_pos, word.size()) != word) return false;
        m_pos += word.size();
        return true;
    }

    bool Value(JsonValue& out, int depth) {
        if (depth > MAX_DEPTH) return Fail("nested too deeply");
        if (m_pos >= m_text.size()) return Fail("expected a value");
        char c = m_text[m_pos];
        if (c == '{') return Object(out, depth);
        if (c == '[') return Array(out, depth);
        if (c == '"') {
            out.kind = JsonValue::Kind::String;
            return String(out.string);
        }
        if (Literal("true")) {
            out.kind = JsonValue::Kind::Bool;
            out.boolean = true;
            return true;
        }
        if (Literal("false")) {
            out.kind = JsonValue::Kind::Bool;
            out.boolean = false;
            return true;
        }
        if (Literal("null")) {
            out.kind = JsonValue::Kind::Null;
            return true;
        }
        if (c == '-' || (c >= '0' && c <= '9')) return Number(out);
        return Fail(std::string("unexpected character '") + c + "'");
    }

    bool Number(JsonValue& out) {
        size_t start = m_pos;
        auto digits = [&] {
            size_t from = m_pos;
            while (m_pos < m_text.size() && m_text[m_pos] >= '0' && m_text[m_pos] <= '9') ++m_pos;
            return m_pos > from;
        };
        if (m_text[m_pos] == '-') ++m_pos;
        if (m_pos < m_text.size() && m_text[m_pos] == '0') {
            ++m_pos;
        } else if (!digits()) {
            return Fail("a number needs digits");
        }
        if (m_pos < m_text.size() && m_text[m_pos] == '.') {
            ++m_pos;
            if (!digits()) return Fail("a fraction needs digits");
        }
        if (m_pos < m_text.size() && (m_text[m_pos] == 'e' || m_text[m_pos] == 'E')) {
            ++m_pos;
            if (m_pos < m_text.size() && (m_text[m_pos] == '+' || m_text[m_pos] == '-')) ++m_pos;
            if (!digits()) return Fail("an exponent needs digits");
        }
        std::string copy(m_text.substr(start, m_pos - start));
        out.kind = JsonValue::Kind::Number;
        out.number = std::strtod(copy.c_str(), nullptr);
        return true;
    }

    static void AppendUtf8(std::string& out, unsigned code) {
        if (code < 0x80) {
            out += static_cast<char>(code);
        } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else if (code < 0x10000) {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (code >> 18));
            out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
        }
    }

    bool Hex4(unsigned& code) {
        if (m_pos + 4 > m_text.size()) return Fail("\\u needs 4 hex digits");
        code = 0;
        for (int i = 0; i < 4; ++i) {
            char h = m_text[m_pos++];
            code <<= 4;
            if (h >= '0' && h <= '9') {
                code |= static_cast<unsigned>(h - '0');
            } else if (h >= 'a' && h <= 'f') {
                code |= static_cast<unsigned>(h - 'a' + 10);
            } else if (h >= 'A' && h <= 'F') {
                code |= static_cast<unsigned>(h - 'A' + 10);
            } else {
                return Fail("\\u needs 4 hex digits");
            }
        }
        return true;
    }

    bool String(std::string& out) {
        ++m_pos;  // the opening quote
        out.clear();
        while (true) {
            if (m_pos >= m_text.size()) return Fail("unterminated string");
            char c = m_text[m_pos++];
            if (c == '"') return true;
            if (static_cast<unsigned char>(c) < 0x20) {
                return Fail("control character in a string");
            }
            if (c != '\\') {
                out += c;
                continue;
            }
            if (m_pos >= m_text.size()) return Fail("unterminated string");
            char e = m_text[m_pos++];
            switch (e) {
                case '"':
                    out += '"';
                    break;
                case '\\':
                    out += '\\';
                    break;
                case '/':
                    out += '/';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u': {
                    unsigned code = 0;
                    if (!Hex4(code)) return false;
                    if (code >= 0xD800 && code < 0xDC00 && m_text.substr(m_pos, 2) == "\\u") {
                        m_pos += 2;
                        unsigned low = 0;
                        if (!Hex4(low)) return false;
                        if (low < 0xDC00 || low >= 0xE000) {
                            return Fail("unpaired surrogate");
                        }
                        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
                    }
                    AppendUtf8(out, code);
                    break;
                }
                default:
                    return Fail(std::string("bad escape \\") + e);
            }
        }
    }

    bool Array(JsonValue& out, int depth) {
        ++m_pos;
        out.kind = JsonValue::Kind::Array;
        SkipSpace();
        if (m_pos < m_text.size() && m_text[m_pos] == ']') {
            ++m_pos;
            return true;
        }
        while (true) {
            JsonValue item;
            SkipSpace();
            if (!Value(item, depth + 1)) return false;
            out.array.push_back(std::move(item));
            SkipSpace();
            if (m_pos >= m_text.size()) return Fail("unterminated array");
            char c = m_text[m_pos++];
            if (c == ']') return true;
            if (c != ',') return Fail("expected ',' or ']' in an array");
        }
    }

    bool Object(JsonValue& out, int depth) {
        ++m_pos;
        out.kind = JsonValue::Kind::Object;
        SkipSpace();
        if (m_pos < m_text.size() && m_text[m_pos] == '}') {
            ++m_pos;
            return true;
        }
        while (true) {
            SkipSpace();
            if (m_pos >= m_text.size() || m_text[m_pos] != '"') {
                return Fail("expected a member name");
            }
            std::string key;
            if (!String(key)) return false;
            SkipSpace();
            if (m_pos >= m_text.size() || m_text[m_pos] != ':') {
                return Fail("expected ':' after a member name");
            }
            ++m_pos;
            SkipSpace();
            JsonValue item;
            if (!Value(item, depth + 1)) return false;
            out.object[key] = std::move(item);
            SkipSpace();
            if (m_pos >= m_text.size()) return Fail("unterminated object");
            char c = m_text[m_pos++];
            if (c == '}') return true;
            if (c != ',') return Fail("expected ',' or '}' in an object");
        }
    }

    std::string_view m_text;
    std::string* m_error;
    size_t m_pos = 0;
};

// A number as JSON: enough digits for a millimetre pose and a heading; not-finite is null
// (JSON has no NaN), so one bad value cannot make the whole line unreadable.
void AppendNumber(std::string& out, double value) {
    if (!std::isfinite(value)) {
        out += "null";
        return;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    out += buffer;
}

bool ValidUtf8(std::string_view text) {
    size_t i = 0;
    while (i < text.size()) {
        auto byte = static_cast<unsigned char>(text[i]);
        size_t more = byte < 0x80           ? 0
                      : (byte >> 5) == 0x6  ? 1
                      : (byte >> 4) == 0xE  ? 2
                      : (byte >> 3) == 0x1E ? 3
                                            : 4;
        if (more == 4 || i + more >= text.size()) return false;
        for (size_t k = 1; k <= more; ++k) {
            if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return false;
        }
        i += more + 1;
    }
    return true;
}

}  // namespace

const JsonValue* JsonValue::Find(const std::string& key) const {
    if (kind != Kind::Object) return nullptr;
    auto it = object.find(key);
    return it == object.end() ? nullptr : &it->second;
}

std::optional<JsonValue> ParseJson(std::string_view text, std::string* error) {
    return Parser(text, error).Document();
}

std::string JsonQuote(std::string_view text) {
    // A browser drops a WebSocket whose text is not UTF-8, so a name in some other encoding
    // (a robot names itself) is shown with its non-ASCII bytes as '?' instead.
    bool utf8 = ValidUtf8(text);
    std::string out = "\"";
    for (char c : text) {
        if (!utf8 && static_cast<unsigned char>(c) >= 0x80) {
            out += '?';
            continue;
        }
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
                    out += buffer;
                } else {
                    out += c;
                }
        }
    }
    out += '"';
    return out;
}

std::string SnapshotJson(const WorldState& state, const std::vector<MonitorRobotInfo>& info,
                         bool paused, double speed, uint64_t t_ms) {
    std::string out;
    out.reserve(256 + 220 * state.robots.size());
    out += "{\"type\":\"snapshot\",\"t_ms\":" + std::to_string(t_ms);
    out += ",\"tick\":" + std::to_string(state.tick);
    out += paused ? ",\"paused\":true" : ",\"paused\":false";
    out += ",\"speed\":";
    AppendNumber(out, speed);
    out += ",\"score\":[" + std::to_string(state.score[0]) + "," + std::to_string(state.score[1]) +
           "]";
    out += ",\"last_touch\":" + std::to_string(state.last_touch_id);
    out += ",\"ball\":{\"x\":";
    AppendNumber(out, state.ball.x);
    out += ",\"y\":";
    AppendNumber(out, state.ball.y);
    out += ",\"vx\":";
    AppendNumber(out, state.ball.vx);
    out += ",\"vy\":";
    AppendNumber(out, state.ball.vy);
    out += "},\"robots\":[";
    bool first = true;
    for (const Robot& robot : state.robots) {
        double head_pan = 0.0;
        std::string name = robot.name;
        const MonitorRobotInfo* radio = nullptr;
        for (const MonitorRobotInfo& extra : info) {
            if (extra.id != robot.id) continue;
            head_pan = extra.head_pan_rad;
            if (!extra.name.empty()) name = extra.name;
            radio = &extra;
        }
        if (!first) out += ',';
        first = false;
        out += "{\"id\":" + std::to_string(robot.id);
        out += ",\"name\":" + JsonQuote(name);
        out += robot.team == Team::Red ? ",\"team\":\"red\"" : ",\"team\":\"blue\"";
        out += ",\"x\":";
        AppendNumber(out, robot.x);
        out += ",\"y\":";
        AppendNumber(out, robot.y);
        out += ",\"heading\":";
        AppendNumber(out, robot.heading);
        out += ",\"head_pan\":";
        AppendNumber(out, head_pan);
        out += ",\"length\":";
        AppendNumber(out, robot.length);
        out += ",\"width\":";
        AppendNumber(out, robot.width);
        out += robot.frozen ? ",\"frozen\":true" : ",\"frozen\":false";
        if (radio != nullptr) {
            out += ",\"radio\":{\"sent\":" + std::to_string(radio->radio_sent) +
                   ",\"received\":" + std::to_string(radio->radio_received) +
                   ",\"lost\":" + std::to_string(radio->radio_lost) + "}";
            out += ",\"ports\":[";
            for (size_t k = 0; k < radio->ports.size(); ++k) {
                const MonitorRobotInfo::Port& port = radio->ports[k];
                if (k > 0) out += ',';
                out += "{\"protocol\":" + JsonQuote(port.protocol) +
                       ",\"robot\":" + std::to_string(port.robot_port) +
                       ",\"host\":" + std::to_string(port.host_port) + "}";
            }
            out += "]";
        }
        out += robot.off_field ? ",\"off_field\":true}" : ",\"off_field\":false}";
    }
    out += "]}";
    return out;
}

}  // namespace world
