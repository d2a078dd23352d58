#include "NpyHeader.h"

#include <limits>

#include "parley/base/Error.h"

namespace parley::npy {
namespace {

// A cursor over the dict literal. Only what numpy (and Python 2 era numpy) writes is accepted:
// quoted keys, a quoted descr, True/False, and a tuple of non-negative integers.
class HeaderParser {
public:
    HeaderParser(const std::string& text, const std::string& path) : s_(text), path_(path) {}

    Header parse() {
        Header h;
        bool seenDescr = false, seenOrder = false, seenShape = false;
        skipSpace();
        expect('{');
        skipSpace();
        while (peek() != '}') {
            const std::string key = quoted("key");
            skipSpace();
            expect(':');
            skipSpace();
            if (key == "descr") {
                once(seenDescr, key);
                if (peek() == '[') fail("structured dtypes are not supported (need a float32 or float64 array)");
                h.descr = quoted("descr");
            } else if (key == "fortran_order") {
                once(seenOrder, key);
                h.fortranOrder = boolean();
            } else if (key == "shape") {
                once(seenShape, key);
                h.shape = tuple();
            } else {
                fail("unexpected key '" + key + "' in header");
            }
            skipSpace();
            if (peek() == ',') {
                ++i_;
                skipSpace();
            } else if (peek() != '}') {
                fail("expected ',' or '}' in header");
            }
        }
        ++i_;
        skipSpace();
        if (i_ != s_.size()) fail("unexpected text after the header dict");
        if (!seenDescr || !seenOrder || !seenShape)
            fail("header lacks '" + std::string(!seenDescr ? "descr" : !seenOrder ? "fortran_order" : "shape") + "'");
        return h;
    }

private:
    const std::string& s_;
    const std::string& path_;
    std::size_t i_ = 0;

    [[noreturn]] void fail(const std::string& problem) const {
        throw Error(path_, "bad npy header: " + problem + " at offset " + std::to_string(i_));
    }
    char peek() const {
        if (i_ >= s_.size()) fail("header ends early");
        return s_[i_];
    }
    void skipSpace() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }
    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++i_;
    }
    void once(bool& seen, const std::string& key) const {
        if (seen) fail("key '" + key + "' appears twice");
        seen = true;
    }
    std::string quoted(const char* what) {
        const char q = peek();
        if (q != '\'' && q != '"') fail(std::string("expected a quoted ") + what);
        const std::size_t start = ++i_;
        while (peek() != q) {
            if (s_[i_] == '\\') fail("escapes are not supported in header strings");
            ++i_;
        }
        return s_.substr(start, i_++ - start);
    }
    bool boolean() {
        if (s_.compare(i_, 4, "True") == 0) return i_ += 4, true;
        if (s_.compare(i_, 5, "False") == 0) return i_ += 5, false;
        fail("expected True or False");
    }
    std::size_t integer() {
        if (peek() == '-') fail("negative dimension in shape");
        if (peek() < '0' || peek() > '9') fail("expected an integer dimension");
        std::size_t v = 0;
        while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') {
            const std::size_t d = std::size_t(s_[i_++] - '0');
            if (v > (std::numeric_limits<std::size_t>::max() - d) / 10) fail("dimension too large");
            v = v * 10 + d;
        }
        if (i_ < s_.size() && s_[i_] == 'L') ++i_;  // Python 2 longs: (3L, 4L)
        return v;
    }
    std::vector<std::size_t> tuple() {
        std::vector<std::size_t> dims;
        expect('(');
        skipSpace();
        bool trailingComma = false;
        while (peek() != ')') {
            dims.push_back(integer());
            skipSpace();
            trailingComma = false;
            if (peek() == ',') {
                ++i_;
                trailingComma = true;
                skipSpace();
            } else if (peek() != ')') {
                fail("expected ',' or ')' in shape");
            }
        }
        // "(5)" is the integer 5 in Python, not a shape; numpy itself rejects it.
        if (dims.size() == 1 && !trailingComma) fail("shape '(n)' is not a tuple (expected '(n,)')");
        ++i_;
        return dims;
    }
};

}  // namespace

Header parseHeader(const std::string& text, const std::string& path) { return HeaderParser(text, path).parse(); }

std::string formatHeader(const std::vector<std::size_t>& shape) {
    std::string dims;
    for (std::size_t i = 0; i < shape.size(); ++i) dims += (i ? ", " : "") + std::to_string(shape[i]);
    if (shape.size() == 1) dims += ",";
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + dims + "), }";
    // numpy >= 1.24 leaves room for the first axis to grow to 21 digits so appending writers can
    // rewrite the header in place; matching it keeps our files byte-identical to np.save's.
    if (!shape.empty()) {
        const std::size_t digits = std::to_string(shape[0]).size();
        if (digits < 21) header.append(21 - digits, ' ');
    }
    return header;
}

}  // namespace parley::npy
