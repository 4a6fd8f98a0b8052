#include "core/params/param.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace hexafly {

using nlohmann::json;

std::string formatExact(double v) {
    if (!std::isfinite(v))
        return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

namespace {

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string unitSuffix(const ParamInfo& p) {
    return p.unit.empty() ? "" : " " + p.unit;
}

std::string interval(const ParamInfo& p) {
    return std::string(p.loOpen ? "(" : "[") + number(p.lo) + ", " + number(p.hi) + (p.hiOpen ? ")" : "]");
}

bool inRange(const ParamInfo& p, double v) {
    if (!std::isfinite(v))
        return false;
    if (p.loOpen ? v <= p.lo : v < p.lo)
        return false;
    return p.hiOpen ? v < p.hi : v <= p.hi;
}

[[noreturn]] void fail(const ParamInfo& p, const std::string& what) {
    throw ParamError(p.name, what);
}

void checkNumber(const ParamInfo& p, const json& v, const char* what) {
    if (!v.is_number())
        fail(p, std::string("must be ") + what + " in " + p.rangeText() + ", got " + jsonText(v));
    if (!inRange(p, v.get<double>()))
        fail(p, "must be in " + p.rangeText() + ", got " + jsonText(v));
}

double parseNumberText(const ParamInfo& p, const std::string& text) {
    if (text.empty())
        fail(p, "needs a number, got an empty value");
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v))
        fail(p, "'" + text + "' is not a finite number");
    return v;
}

}  // namespace

std::string ParamInfo::rangeText() const {
    switch (type) {
    case ParamType::Real:
    case ParamType::Integer: return interval(*this) + unitSuffix(*this);
    case ParamType::Bool: return "true|false";
    case ParamType::Choice: {
        std::string s;
        for (const std::string& c : choices)
            s += (s.empty() ? "" : "|") + c;
        return s;
    }
    case ParamType::Text: return "text";
    case ParamType::Reals:
        return (count ? std::to_string(count) : "1-" + std::to_string(maxCount)) + " values in " + interval(*this) +
               unitSuffix(*this);
    case ParamType::Json: return "structured";
    }
    return "";
}

void checkParamValue(const ParamInfo& p, const json& v) {
    if (v.is_null()) {
        if (!p.nullable)
            fail(p, "must not be null");
        return;
    }
    switch (p.type) {
    case ParamType::Real: checkNumber(p, v, "a number"); return;
    case ParamType::Integer:
        checkNumber(p, v, "an integer");
        if (!v.is_number_integer() && std::floor(v.get<double>()) != v.get<double>())
            fail(p, "must be an integer, got " + jsonText(v));
        return;
    case ParamType::Bool:
        if (!v.is_boolean())
            fail(p, "must be true or false, got " + jsonText(v));
        return;
    case ParamType::Choice:
        if (!v.is_string())
            fail(p, "must be one of " + p.rangeText() + ", got " + jsonText(v));
        for (const std::string& c : p.choices)
            if (v.get<std::string>() == c)
                return;
        fail(p, "must be one of " + p.rangeText() + ", got " + jsonText(v));
    case ParamType::Text:
        if (!v.is_string() || v.get<std::string>().empty())
            fail(p, "must be a non-empty string, got " + jsonText(v));
        return;
    case ParamType::Reals: {
        if (!v.is_array() || v.empty() || (p.count && v.size() != p.count) || v.size() > p.maxCount)
            fail(p, "must be a list of " + p.rangeText() + ", got " + jsonText(v));
        for (const json& e : v)
            if (!e.is_number() || !inRange(p, e.get<double>()))
                fail(p, "every value must be in " + interval(p) + unitSuffix(p) + ", got " + jsonText(v));
        return;
    }
    case ParamType::Json:
        try {
            if (p.check)
                p.check(v);
        } catch (const ParamError&) {
            throw;
        } catch (const std::exception& e) {
            fail(p, e.what());
        }
        return;
    }
}

json parseParamText(const ParamInfo& p, const std::string& text) {
    json v;
    if (p.nullable && (text == "null" || text == "auto")) {
        v = nullptr;
    } else {
        switch (p.type) {
        case ParamType::Real: v = parseNumberText(p, text); break;
        case ParamType::Integer: {
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
                fail(p, "needs a non-negative integer, got '" + text + "'");
            v = std::stoll(text);
            break;
        }
        case ParamType::Bool:
            if (text == "true" || text == "on" || text == "1")
                v = true;
            else if (text == "false" || text == "off" || text == "0")
                v = false;
            else
                fail(p, "must be true or false, got '" + text + "'");
            break;
        case ParamType::Choice:
        case ParamType::Text: v = text; break;
        case ParamType::Reals: {
            v = json::array();
            std::size_t start = 0;
            while (true) {
                const auto comma = text.find(',', start);
                v.push_back(parseNumberText(p, text.substr(start, comma - start)));
                if (comma == std::string::npos)
                    break;
                start = comma + 1;
            }
            break;
        }
        case ParamType::Json:
            if (p.parseText) {
                try {
                    v = p.parseText(text);
                } catch (const ParamError&) {
                    throw;
                } catch (const std::exception& e) {
                    fail(p, e.what());
                }
            } else {
                try {
                    v = json::parse(text);
                } catch (const json::exception&) {
                    fail(p, "'" + text + "' is not valid JSON");
                }
            }
            break;
        }
    }
    checkParamValue(p, v);
    return v;
}

std::string jsonText(const json& v, int indent) {
    return v.dump(indent, ' ', false, json::error_handler_t::replace);
}

std::string formatParamValue(const json& v) {
    if (v.is_null())
        return "null";
    if (v.is_string())
        return v.get<std::string>();
    if (v.is_number_float())
        return formatExact(v.get<double>());
    if (v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_number(); })) {
        std::string s;
        for (const json& e : v)
            s += (s.empty() ? "" : ",") + formatParamValue(e);
        return s;
    }
    return jsonText(v);
}

}  // namespace hexafly
