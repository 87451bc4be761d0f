#include "json_limits.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "scene.h"

namespace medusa {
namespace {

constexpr size_t kMaxKeyShown = 40;     // characters of an object key shown in a path
constexpr size_t kMaxPathParts = 10;    // path components shown before "..."
constexpr size_t kMaxNumberShown = 40;  // characters of a number literal shown

// One open array or object, and where in it the scan is.
struct Container {
    bool isObject = false;
    bool hasKey = false;  // object: a key has been read
    std::string key;      // object: the last key read (cut to kMaxKeyShown)
    size_t index = 0;     // array: the index of the current element
};

class LimitScanner {
public:
    LimitScanner(const std::string& text, const std::string& file) : text_(text), file_(file) {}

    void scan()
    {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '"') {
                if (!string_token()) return;
            } else if (c == '/') {
                if (!comment()) return;
            } else if (c == '[' || c == '{') {
                open(c == '{');
            } else if (c == ']' || c == '}') {
                if (stack_.empty()) return;
                stack_.pop_back();
                ++pos_;
            } else if (c == ',') {
                if (!stack_.empty() && !stack_.back().isObject) ++stack_.back().index;
                expectKey_ = !stack_.empty() && stack_.back().isObject;
                ++pos_;
            } else if (c == '-' || (c >= '0' && c <= '9')) {
                number_token();
            } else {
                ++pos_;
            }
        }
    }

private:
    void open(bool isObject)
    {
        if (int(stack_.size()) >= kMaxJsonDepth)
            fail(pos_, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        stack_.push_back({isObject, false, {}, 0});
        expectKey_ = isObject;
        ++pos_;
    }

    // Reads a string from its opening quote; false when it does not end.
    bool string_token()
    {
        size_t end = pos_ + 1;
        while (end < text_.size() && text_[end] != '"') end += text_[end] == '\\' ? 2 : 1;
        if (end >= text_.size()) return false;
        if (expectKey_ && !stack_.empty()) {
            stack_.back().hasKey = true;
            stack_.back().key = text_.substr(pos_ + 1, std::min(end - pos_ - 1, kMaxKeyShown));
            if (end - pos_ - 1 > kMaxKeyShown) stack_.back().key += "...";
            expectKey_ = false;
        }
        pos_ = end + 1;
        return true;
    }

    // Skips a // or /* */ comment; false for anything else.
    bool comment()
    {
        if (text_.compare(pos_, 2, "//") == 0) {
            const size_t end = text_.find('\n', pos_);
            pos_ = end == std::string::npos ? text_.size() : end + 1;
            return true;
        }
        if (text_.compare(pos_, 2, "/*") == 0) {
            const size_t end = text_.find("*/", pos_ + 2);
            if (end == std::string::npos) return false;
            pos_ = end + 2;
            return true;
        }
        return false;
    }

    void number_token()
    {
        const size_t start = pos_;
        while (pos_ < text_.size() && std::string_view("+-.eE0123456789").find(text_[pos_]) != std::string_view::npos)
            ++pos_;
        const std::string literal = text_.substr(start, pos_ - start);
        errno = 0;
        const double value = std::strtod(literal.c_str(), nullptr);
        if (std::isinf(value) || (errno == ERANGE && std::abs(value) > 1.0)) {
            const std::string shown =
                literal.size() > kMaxNumberShown
                    ? literal.substr(0, kMaxNumberShown) + "... (" + std::to_string(literal.size()) + " characters)"
                    : literal;
            fail(start, "number out of range: " + shown);
        }
    }

    // The key path of the value being scanned: "shots[0].position[0][0]...".
    std::string path() const
    {
        std::string out;
        size_t parts = 0;
        for (const Container& c : stack_) {
            if (c.isObject && !c.hasKey) break;  // before the object's first key
            if (++parts > kMaxPathParts) return out + "...";
            if (!c.isObject) {
                out += '[';
                out += std::to_string(c.index);
                out += ']';
                continue;
            }
            if (!out.empty()) out += '.';
            out += c.key;
        }
        return out;
    }

    [[noreturn]] void fail(size_t offset, const std::string& why) const
    {
        const std::string where = path();
        throw InputError(file_ + ":" + line_and_column(text_, offset) + ": " + (where.empty() ? "" : where + ": ") +
                         why);
    }

    const std::string& text_;
    const std::string& file_;
    size_t pos_ = 0;
    std::vector<Container> stack_;
    bool expectKey_ = false;
};

}  // namespace

std::string line_and_column(const std::string& text, size_t offset)
{
    offset = std::min(offset, text.size());
    const auto begin = text.begin();
    const size_t line = 1 + size_t(std::count(begin, begin + long(offset), '\n'));
    const size_t lineStart = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
    const size_t column = offset - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
    return std::to_string(line) + ":" + std::to_string(column);
}

void check_json_limits(const std::string& text, const std::string& file)
{
    LimitScanner(text, file).scan();
}

}  // namespace medusa
