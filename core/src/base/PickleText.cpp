// Text arguments of the pickle opcodes: Python string literals (protocol 0 STRING),
// raw-unicode-escape (protocol 0 UNICODE) and the latin-1 round trip of protocol-2 bytes.
#include "base/PickleText.h"

#include <charconv>
#include <cstdint>

namespace parley::pickle {
namespace {

void appendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
        out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
        out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
        out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
}

}  // namespace

std::optional<std::string> utf8ToLatin1(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            out.push_back(static_cast<char>(c));
        } else if ((c & 0xE0) == 0xC0 && i + 1 < text.size()) {
            const std::uint32_t cp = ((c & 0x1Fu) << 6) | (static_cast<unsigned char>(text[++i]) & 0x3Fu);
            if (cp > 0xFF) return std::nullopt;
            out.push_back(static_cast<char>(cp));
        } else {
            return std::nullopt;
        }
    }
    return out;
}

std::optional<std::string> decodeStringLiteral(const std::string& literal) {
    if (literal.size() < 2 || (literal.front() != '\'' && literal.front() != '"') || literal.back() != literal.front())
        return std::nullopt;
    std::string out;
    for (std::size_t i = 1; i + 1 < literal.size(); ++i) {
        char c = literal[i];
        if (c != '\\') {
            out.push_back(c);
            continue;
        }
        if (++i + 1 > literal.size() - 1) return std::nullopt;
        c = literal[i];
        switch (c) {
            case 'n': out.push_back('\n'); break;
            case 'r': out.push_back('\r'); break;
            case 't': out.push_back('\t'); break;
            case 'a': out.push_back('\a'); break;
            case 'b': out.push_back('\b'); break;
            case 'f': out.push_back('\f'); break;
            case 'v': out.push_back('\v'); break;
            case 'x': {
                if (i + 2 > literal.size() - 2) return std::nullopt;
                unsigned v = 0;
                auto [ptr, ec] = std::from_chars(literal.data() + i + 1, literal.data() + i + 3, v, 16);
                if (ec != std::errc() || ptr != literal.data() + i + 3) return std::nullopt;
                out.push_back(static_cast<char>(v));
                i += 2;
                break;
            }
            default:
                if (c >= '0' && c <= '7') {
                    unsigned v = 0;
                    int digits = 0;
                    while (digits < 3 && i < literal.size() - 1 && literal[i] >= '0' && literal[i] <= '7') {
                        v = v * 8 + unsigned(literal[i] - '0');
                        ++i;
                        ++digits;
                    }
                    --i;
                    out.push_back(static_cast<char>(v & 0xFF));
                } else {
                    out.push_back(c);  // \\ \' \" and unknown escapes keep the character
                }
        }
    }
    return out;
}

std::optional<std::string> decodeRawUnicodeEscape(const std::string& raw) {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '\\' && i + 1 < raw.size() && (raw[i + 1] == 'u' || raw[i + 1] == 'U')) {
            const std::size_t digits = raw[i + 1] == 'u' ? 4 : 8;
            if (i + 2 + digits > raw.size()) return std::nullopt;
            std::uint32_t cp = 0;
            auto [ptr, ec] = std::from_chars(raw.data() + i + 2, raw.data() + i + 2 + digits, cp, 16);
            if (ec != std::errc() || ptr != raw.data() + i + 2 + digits || cp > 0x10FFFF) return std::nullopt;
            appendUtf8(out, cp);
            i += 1 + digits;
        } else {
            appendUtf8(out, static_cast<unsigned char>(raw[i]));
        }
    }
    return out;
}

}  // namespace parley::pickle
