#include "base/PickleReader.h"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <optional>
#include <unordered_map>

#include "base/PickleText.h"
#include "parley/base/Error.h"

namespace parley::pickle {
namespace {

// Each opcode byte can make a value of ~150 bytes, so a 100 MB pickle of ')' would need 15 GB.
// Templates and region masks are a few dozen values; 262144 is far beyond any real file.
constexpr std::size_t kMaxValues = std::size_t(1) << 18;

class Machine {
public:
    Machine(const std::string& path, const std::string& bytes, Arena& arena)
        : path_(path), data_(reinterpret_cast<const unsigned char*>(bytes.data())), size_(bytes.size()), arena_(arena) {
    }

    Value* run();

private:
    const std::string& path_;
    const unsigned char* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
    std::size_t opcodeAt_ = 0;
    Arena& arena_;
    std::vector<Value*> stack_;
    std::vector<std::size_t> marks_;
    std::unordered_map<std::uint64_t, Value*> memo_;

    [[noreturn]] void fail(const std::string& problem) const {
        throw Error(path_, "corrupt pickle: " + problem + " (opcode at byte " + std::to_string(opcodeAt_) + ")");
    }
    void need(std::uint64_t n) const {
        if (n > size_ - pos_)
            throw Error(path_, "truncated pickle: needs " + std::to_string(n) + " more bytes at byte " +
                                   std::to_string(pos_) + " but the file ends after " + std::to_string(size_ - pos_));
    }
    std::uint64_t little(int bytes) {
        need(static_cast<std::size_t>(bytes));
        std::uint64_t v = 0;
        for (int i = 0; i < bytes; ++i) v |= std::uint64_t(data_[pos_ + i]) << (8 * i);
        pos_ += static_cast<std::size_t>(bytes);
        return v;
    }
    std::string take(std::uint64_t n) {
        if (n > size_ - pos_) need(n);
        std::string s(reinterpret_cast<const char*>(data_ + pos_), static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        return s;
    }
    std::string line() {
        const void* nl = std::memchr(data_ + pos_, '\n', size_ - pos_);
        if (!nl) throw Error(path_, "truncated pickle: text argument at byte " + std::to_string(pos_) + " has no end");
        const std::size_t end = static_cast<std::size_t>(static_cast<const unsigned char*>(nl) - data_);
        std::string s(reinterpret_cast<const char*>(data_ + pos_), end - pos_);
        pos_ = end + 1;
        if (!s.empty() && s.back() == '\r') s.pop_back();
        return s;
    }

    std::size_t floor() const { return marks_.empty() ? 0 : marks_.back(); }
    void push(Value* v) { stack_.push_back(v); }
    Value* pop() {
        if (stack_.size() <= floor()) fail("stack underflow");
        Value* v = stack_.back();
        stack_.pop_back();
        return v;
    }
    Value* top() {
        if (stack_.size() <= floor()) fail("stack underflow");
        return stack_.back();
    }
    std::vector<Value*> popMark() {
        if (marks_.empty()) fail("no MARK to pop to");
        const std::size_t mark = marks_.back();
        marks_.pop_back();
        std::vector<Value*> items(stack_.begin() + static_cast<std::ptrdiff_t>(mark), stack_.end());
        stack_.resize(mark);
        return items;
    }

    Value* make(Kind kind) {
        if (++made_ > kMaxValues)
            fail("more than " + std::to_string(kMaxValues) + " objects (not a pickle of templates or masks)");
        return arena_.make(kind);
    }
    std::size_t made_ = 0;
    Value* makeInt(std::int64_t v) {
        Value* x = make(Kind::Int);
        x->integer = v;
        return x;
    }
    Value* makeBool(bool b) {
        Value* x = make(Kind::Bool);
        x->boolean = b;
        return x;
    }
    Value* makeText(Kind kind, std::string s) {
        Value* x = make(kind);
        x->text = std::move(s);
        return x;
    }
    Value* makeSequence(Kind kind, std::vector<Value*> items) {
        Value* x = make(kind);
        x->items = std::move(items);
        return x;
    }
    Value* makeLong(const std::string& bytes) {  // little-endian two's complement
        if (bytes.size() > 8) fail("integer wider than 64 bits");
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < bytes.size(); ++i)
            v |= std::uint64_t(static_cast<unsigned char>(bytes[i])) << (8 * i);
        if (!bytes.empty() && bytes.size() < 8 && (static_cast<unsigned char>(bytes.back()) & 0x80))
            v |= ~std::uint64_t(0) << (8 * bytes.size());
        return makeInt(static_cast<std::int64_t>(v));
    }

    std::int64_t decimal(const std::string& text) {
        std::string_view s(text);
        if (!s.empty() && s.back() == 'L') s.remove_suffix(1);
        if (!s.empty() && s.front() == '+') s.remove_prefix(1);
        std::int64_t v = 0;
        auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || ptr != s.data() + s.size()) fail("bad integer '" + text + "'");
        return v;
    }
    std::string textArgument(std::optional<std::string> decoded, const char* opcode) {
        if (!decoded) fail(std::string(opcode) + " argument is not a valid literal");
        return std::move(*decoded);
    }
    void memoPut(std::uint64_t index) { memo_[index] = top(); }
    Value* memoGet(std::uint64_t index) {
        auto it = memo_.find(index);
        if (it == memo_.end()) fail("memo entry " + std::to_string(index) + " was never stored");
        return it->second;
    }
    Value* reduce(Value* callable, Value* arguments);
    void step(unsigned char op);
    bool stopped_ = false;
};

// Records the call; only the pure byte conversions Python 3 uses for protocol-2 bytes are done.
Value* Machine::reduce(Value* callable, Value* arguments) {
    if (callable->kind == Kind::Global && arguments->kind == Kind::Tuple) {
        const auto& args = arguments->items;
        if (callable->text == "_codecs.encode" && args.size() == 2 && args[0]->kind == Kind::Text &&
            args[1]->isText() && (args[1]->text == "latin1" || args[1]->text == "latin-1")) {
            std::optional<std::string> bytes = utf8ToLatin1(args[0]->text);
            if (!bytes) fail("_codecs.encode argument is not latin-1 text");
            return makeText(Kind::Bytes, std::move(*bytes));
        }
        if ((callable->text == "__builtin__.bytes" || callable->text == "builtins.bytes") && args.empty())
            return makeText(Kind::Bytes, {});
    }
    Value* object = make(Kind::Object);
    object->callable = callable;
    object->arguments = arguments;
    return object;
}

void Machine::step(unsigned char op) {
    switch (op) {
        case 0x80: {  // PROTO
            const auto version = little(1);
            if (version > 5) fail("unsupported pickle protocol " + std::to_string(version));
            break;
        }
        case 0x95: {  // FRAME: a length hint; the opcodes inside are read as usual
            const auto length = little(8);
            if (length > size_ - pos_) need(length);
            break;
        }
        case '.': stopped_ = true; break;
        case '(': marks_.push_back(stack_.size()); break;
        case '}': push(make(Kind::Dict)); break;
        case ']': push(make(Kind::List)); break;
        case ')': push(make(Kind::Tuple)); break;
        case 0x8f: push(make(Kind::Set)); break;  // EMPTY_SET
        case 'd': push(makeSequence(Kind::Dict, popMark())); break;
        case 'l': push(makeSequence(Kind::List, popMark())); break;
        case 't': push(makeSequence(Kind::Tuple, popMark())); break;
        case 0x91: push(makeSequence(Kind::Set, popMark())); break;  // FROZENSET
        case 0x85: {
            Value* a = pop();
            push(makeSequence(Kind::Tuple, {a}));
            break;
        }
        case 0x86: {
            Value* b = pop();
            Value* a = pop();
            push(makeSequence(Kind::Tuple, {a, b}));
            break;
        }
        case 0x87: {
            Value* c = pop();
            Value* b = pop();
            Value* a = pop();
            push(makeSequence(Kind::Tuple, {a, b, c}));
            break;
        }
        case 'a': {
            Value* item = pop();
            Value* list = top();
            if (list->kind != Kind::List) fail("APPEND to a " + describe(*list));
            list->items.push_back(item);
            break;
        }
        case 'e': {
            auto items = popMark();
            Value* list = top();
            if (list->kind != Kind::List) fail("APPENDS to a " + describe(*list));
            list->items.insert(list->items.end(), items.begin(), items.end());
            break;
        }
        case 0x90: {  // ADDITEMS
            auto items = popMark();
            Value* set = top();
            if (set->kind != Kind::Set) fail("ADDITEMS to a " + describe(*set));
            set->items.insert(set->items.end(), items.begin(), items.end());
            break;
        }
        case 's': {
            Value* value = pop();
            Value* key = pop();
            Value* dict = top();
            if (dict->kind != Kind::Dict) fail("SETITEM on a " + describe(*dict));
            dict->items.insert(dict->items.end(), {key, value});
            break;
        }
        case 'u': {
            auto items = popMark();
            Value* dict = top();
            if (dict->kind != Kind::Dict) fail("SETITEMS on a " + describe(*dict));
            if (items.size() % 2) fail("SETITEMS with an odd number of items");
            dict->items.insert(dict->items.end(), items.begin(), items.end());
            break;
        }
        case '0':
            if (!marks_.empty() && marks_.back() == stack_.size()) marks_.pop_back();
            else pop();
            break;
        case '1': popMark(); break;
        case '2': push(top()); break;
        case 'N': push(make(Kind::None)); break;
        case 0x88: push(makeBool(true)); break;
        case 0x89: push(makeBool(false)); break;
        case 'J': push(makeInt(static_cast<std::int32_t>(little(4)))); break;
        case 'K': push(makeInt(static_cast<std::int64_t>(little(1)))); break;
        case 'M': push(makeInt(static_cast<std::int64_t>(little(2)))); break;
        case 0x8a: {
            const auto n = little(1);
            push(makeLong(take(n)));
            break;
        }  // LONG1
        case 0x8b: {
            const auto n = little(4);
            push(makeLong(take(n)));
            break;
        }  // LONG4
        case 'G': {
            const std::string b = take(8);
            std::uint64_t bits = 0;
            for (unsigned char c : b) bits = (bits << 8) | c;  // big-endian
            Value* v = make(Kind::Float);
            std::memcpy(&v->real, &bits, 8);
            push(v);
            break;
        }
        case 'I': {
            const std::string text = line();
            if (text == "00" || text == "01") push(makeBool(text == "01"));
            else push(makeInt(decimal(text)));
            break;
        }
        case 'L': push(makeInt(decimal(line()))); break;
        case 'F': {
            const std::string text = line();
            Value* v = make(Kind::Float);
            auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v->real);
            if (ec != std::errc() || ptr != text.data() + text.size()) fail("bad float '" + text + "'");
            push(v);
            break;
        }
        case 'S': push(makeText(Kind::Bytes, textArgument(decodeStringLiteral(line()), "STRING"))); break;
        case 'V': push(makeText(Kind::Text, textArgument(decodeRawUnicodeEscape(line()), "UNICODE"))); break;
        case 'T': {
            const auto n = little(4);
            push(makeText(Kind::Bytes, take(n)));
            break;
        }  // BINSTRING
        case 'U': {
            const auto n = little(1);
            push(makeText(Kind::Bytes, take(n)));
            break;
        }  // SHORT_BINSTRING
        case 'B': {
            const auto n = little(4);
            push(makeText(Kind::Bytes, take(n)));
            break;
        }  // BINBYTES
        case 'C': {
            const auto n = little(1);
            push(makeText(Kind::Bytes, take(n)));
            break;
        }  // SHORT_BINBYTES
        case 0x8e: {
            const auto n = little(8);
            push(makeText(Kind::Bytes, take(n)));
            break;
        }  // BINBYTES8
        case 0x96: {
            const auto n = little(8);
            push(makeText(Kind::Bytes, take(n)));
            break;
        }  // BYTEARRAY8
        case 'X': {
            const auto n = little(4);
            push(makeText(Kind::Text, take(n)));
            break;
        }  // BINUNICODE
        case 0x8c: {
            const auto n = little(1);
            push(makeText(Kind::Text, take(n)));
            break;
        }  // SHORT_BINUNICODE
        case 0x8d: {
            const auto n = little(8);
            push(makeText(Kind::Text, take(n)));
            break;
        }                         // BINUNICODE8
        case 0x98: top(); break;  // READONLY_BUFFER
        case 'p': memoPut(static_cast<std::uint64_t>(decimal(line()))); break;
        case 'q': memoPut(little(1)); break;
        case 'r': memoPut(little(4)); break;
        case 0x94: memoPut(memo_.size()); break;  // MEMOIZE
        case 'g': push(memoGet(static_cast<std::uint64_t>(decimal(line())))); break;
        case 'h': push(memoGet(little(1))); break;
        case 'j': push(memoGet(little(4))); break;
        case 'c': {
            std::string module = line();
            std::string name = line();
            push(makeText(Kind::Global, module + "." + name));
            break;
        }
        case 0x93: {  // STACK_GLOBAL
            Value* name = pop();
            Value* module = pop();
            if (!name->isText() || !module->isText()) fail("STACK_GLOBAL needs two strings");
            push(makeText(Kind::Global, module->text + "." + name->text));
            break;
        }
        case 'R': {
            Value* args = pop();
            Value* callable = pop();
            push(reduce(callable, args));
            break;
        }
        case 0x81: {  // NEWOBJ
            Value* args = pop();
            Value* cls = pop();
            push(reduce(cls, args));
            break;
        }
        case 0x92: {  // NEWOBJ_EX (keyword arguments are not kept)
            pop();
            Value* args = pop();
            Value* cls = pop();
            push(reduce(cls, args));
            break;
        }
        case 'b': {
            Value* state = pop();
            top()->state = state;
            break;
        }
        case 'P':
        case 'Q': fail("persistent references are not supported");
        case 0x82:
        case 0x83:
        case 0x84: fail("extension-registry references are not supported");
        case 'i':
        case 'o': fail("old-style class instances are not supported");
        case 0x97: fail("out-of-band buffers are not supported");
        default: {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", op);
            fail(std::string("unknown opcode ") + hex);
        }
    }
}

Value* Machine::run() {
    if (size_ == 0) throw Error(path_, "empty file (not a pickle)");
    if (data_[0] != 0x80 && std::strchr("(}])cNKJIVS", data_[0]) == nullptr) throw Error(path_, "not a pickle file");
    while (!stopped_) {
        if (pos_ >= size_) throw Error(path_, "truncated pickle: the file ends before the STOP opcode");
        opcodeAt_ = pos_;
        step(data_[pos_++]);
    }
    return pop();
}

}  // namespace

Value* parse(const std::string& path, const std::string& bytes, Arena& arena) {
    return Machine(path, bytes, arena).run();
}

std::string describe(const Value& value) {
    switch (value.kind) {
        case Kind::None: return "None";
        case Kind::Bool: return "bool";
        case Kind::Int: return "int";
        case Kind::Float: return "float";
        case Kind::Bytes: return "bytes";
        case Kind::Text: return "str";
        case Kind::Tuple: return "tuple";
        case Kind::List: return "list";
        case Kind::Dict: return "dict";
        case Kind::Set: return "set";
        case Kind::Global: return "reference to " + value.text;
        case Kind::Object:
            if (value.callable && value.callable->kind == Kind::Global) {
                const std::string& name = value.callable->text;
                if (name.size() >= 12 && name.compare(name.size() - 12, 12, "_reconstruct") == 0) return "numpy array";
                return name + " object";
            }
            return "object";
    }
    return "value";
}

}  // namespace parley::pickle
