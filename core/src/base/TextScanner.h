#pragma once
// Whitespace-separated tokens over a file held in memory, for the structure checks that run
// before OpenMesh's readers. Tokens are split the way `istream >>` splits them, so a check walks a
// file exactly as the reader will; numbers are judged the way `istream >> float` judges them
// (no nan/inf, nothing out of range), since a token the reader cannot parse leaves its stream
// failed and its loops running on stale values.
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <system_error>

namespace parley::meshio {

class TextScanner {
public:
    explicit TextScanner(std::string_view text, std::size_t from = 0) : text_(text), pos_(from) {}

    // The next token, or false at the end of the text.
    bool token(std::string_view& out) {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
        if (pos_ >= text_.size()) return false;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
        out = text_.substr(start, pos_ - start);
        return true;
    }
    // Like std::getline: skips past the next newline (or to the end).
    void skipLine() {
        const std::size_t eol = text_.find('\n', pos_);
        pos_ = eol == std::string_view::npos ? text_.size() : eol + 1;
    }
    // The next line without its line ending; false at the end of the text.
    bool line(std::string_view& out) {
        if (pos_ >= text_.size()) return false;
        const std::size_t eol = text_.find('\n', pos_);
        const std::size_t end = eol == std::string_view::npos ? text_.size() : eol;
        out = text_.substr(pos_, end - pos_);
        pos_ = eol == std::string_view::npos ? text_.size() : eol + 1;
        return true;
    }
    std::size_t position() const { return pos_; }
    std::size_t remaining() const { return text_.size() - pos_; }

private:
    std::string_view text_;
    std::size_t pos_;
};

inline bool isNumber(std::string_view t) {
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && ptr == t.data() + t.size() && std::isfinite(v);
}

inline bool isInteger(std::string_view t, long long& value) {
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    return !t.empty() && ec == std::errc() && ptr == t.data() + t.size();
}

}  // namespace parley::meshio
