#include "pipeline/case/ParamGroup.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <map>

namespace sabo {

std::string Key::array() const {
    const auto b = declared_.find("[]");
    return b == std::string::npos ? std::string() : declared_.substr(0, b);
}

std::string Key::at(std::size_t element) const {
    const auto b = declared_.find("[]");
    if (b == std::string::npos) return declared_;
    return fmt::format("{}[{}]{}", declared_.substr(0, b), element, declared_.substr(b + 2));
}

Check::Check(const CaseFile& cf, const std::string& array, std::optional<std::size_t> element, ValueText value)
    : cf_(cf), element_(element), value_(std::move(value)) {
    if (element) elementName_ = fmt::format("{}[{}]", array, *element);
}

std::string Check::where() const { return elementName_.empty() ? cf_.file().string() : cf_.where(elementName_); }

std::string Check::name(const Key& k) const {
    return element_ && !k.array().empty() && elementName_.rfind(k.array() + "[", 0) == 0 ? k.at(*element_) : k.name();
}

std::string Check::where(const Key& k) const { return cf_.where(name(k)); }

bool Check::has(const Key& k) const { return cf_.has(name(k)); }

std::string Check::chosen(const Key& k) const { return cf_.string(name(k)); }

void Check::fail(const Key& k, const std::string& what) const {
    const auto v = value_(k);
    if (!v) throw std::logic_error("Check::fail: " + k.name() + " is not a key of this group; give its value");
    fail(k, *v, what);
}

void Check::fail(const Key& k, const std::string& value, const std::string& what) const {
    throw InputError(fmt::format("{} = {}: {}", where(k), value, what));
}

void Check::require(const Key& k, const std::string& why) const { cf_.requireKey(name(k), why); }

namespace {
// A fingerprint value as messages show numbers (shortest text that reads back the same
// double, so 0.20000000000000001 reads 0.2); other text as it is.
std::string readable(const std::string& value) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = value.find(',', start);
        const std::string piece = value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        char* end = nullptr;
        const double v = std::strtod(piece.c_str(), &end);
        if (piece.empty() || end != piece.c_str() + piece.size()) return value;
        parts.push_back(fmt::format("{}", v));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return parts.size() == 1 ? parts.front() : fmt::format("[{}]", fmt::join(parts, ", "));
}
}  // namespace

std::vector<std::string> fingerprintChanges(const std::string& before, const std::string& now) {
    auto parse = [](const std::string& text) {
        std::map<std::string, std::string> out;
        std::size_t start = 0;
        while (start < text.size()) {
            std::size_t end = text.find('\n', start);
            if (end == std::string::npos) end = text.size();
            const std::string line = text.substr(start, end - start);
            const auto eq = line.find('=');
            if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
            start = end + 1;
        }
        return out;
    };
    if (!before.empty() && before.find('\n') == std::string::npos)
        return {"the checkpoint was written by an earlier version of sabo, which did not record its parameters "
                "key by key"};
    const auto a = parse(before), b = parse(now);
    std::vector<std::string> out;
    for (const auto& [key, value] : a) {
        auto it = b.find(key);
        if (it == b.end()) out.push_back(fmt::format("{}: {} in the checkpoint, absent now", key, readable(value)));
        else if (it->second != value)
            out.push_back(fmt::format("{}: {} in the checkpoint, {} now", key, readable(value), readable(it->second)));
    }
    for (const auto& [key, value] : b)
        if (!a.count(key)) out.push_back(fmt::format("{}: absent in the checkpoint, {} now", key, readable(value)));
    return out;
}

namespace param {

std::string shown(double v) { return fmt::format("{}", v); }
std::string exact(double v) { return fmt::format("{:.17g}", v); }
std::string shown(const std::vector<double>& v) { return fmt::format("[{}]", fmt::join(v, ", ")); }
std::string exact(const std::vector<double>& v) { return fmt::format("{:.17g}", fmt::join(v, ",")); }
std::string quoted(const std::string& s) { return '"' + s + '"'; }
std::string shown(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& e : v) s += (s.empty() ? "" : ", ") + quoted(e);
    return "[" + s + "]";
}
std::string joined(const std::vector<std::string>& v) { return fmt::format("{}", fmt::join(v, ",")); }

}  // namespace param

}  // namespace sabo
