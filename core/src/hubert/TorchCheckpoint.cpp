#include "TorchCheckpoint.h"

#include <caffe2/serialize/inline_container.h>

#include <cstring>
#include <fstream>
#include <map>
#include <memory>

#include "base/ZipRecordCheck.h"
#include "parley/base/Error.h"

namespace parley::hubert {
namespace {

// Every value lives in the machine's arena and refers to others by raw pointer: destruction is
// flat, so a million nested tuples (a 1 MB data.pkl) cannot overflow the stack the way a chain
// of shared_ptr destructors would, and cycles (a list appended to itself) cannot leak.
struct Value;
using Ref = Value*;
// Real state dicts (fairseq's included) build a few tens of thousands of values.
constexpr std::size_t kMaxValues = std::size_t(1) << 20;

struct Value {
    enum class Kind { None, Bool, Int, Float, Text, Tuple, List, Dict, Global, Object, Storage, Tensor } kind;
    std::int64_t integer = 0;
    double real = 0.0;
    std::string text;                           // Text, Global ("module.name"), Storage record key
    std::vector<Ref> items;                     // Tuple/List; Dict: key, value, key, value ...
    torch::ScalarType dtype = torch::kFloat32;  // Storage
    torch::Tensor tensor;                       // Tensor
    explicit Value(Kind k) : kind(k) {}
};

torch::ScalarType storageType(const std::string& name) {
    static const std::map<std::string, torch::ScalarType> kTypes = {
        {"torch.FloatStorage", torch::kFloat32}, {"torch.DoubleStorage", torch::kFloat64},
        {"torch.HalfStorage", torch::kFloat16},  {"torch.BFloat16Storage", torch::kBFloat16},
        {"torch.LongStorage", torch::kInt64},    {"torch.IntStorage", torch::kInt32},
        {"torch.ShortStorage", torch::kInt16},   {"torch.CharStorage", torch::kInt8},
        {"torch.ByteStorage", torch::kUInt8},    {"torch.BoolStorage", torch::kBool}};
    auto it = kTypes.find(name);
    if (it == kTypes.end()) throw std::runtime_error("unsupported storage type " + name);
    return it->second;
}

class Machine {
public:
    Machine(const std::string& pickle, caffe2::serialize::PyTorchStreamReader& zip) : data_(pickle), zip_(zip) {}

    Ref run() {
        while (pos_ < data_.size()) {
            const unsigned char op = byte();
            if (op == '.') {
                if (stack_.empty()) fail("empty stack at STOP");
                return stack_.back();
            }
            step(op);
        }
        fail("pickle ends without STOP");
        return nullptr;
    }

private:
    const std::string& data_;
    caffe2::serialize::PyTorchStreamReader& zip_;
    std::size_t pos_ = 0;
    std::vector<Ref> stack_;
    std::vector<std::size_t> marks_;
    std::map<std::uint64_t, Ref> memo_;
    std::map<std::string, torch::Tensor> storages_;
    std::vector<std::unique_ptr<Value>> values_;

    Ref make(Value::Kind kind) {
        if (values_.size() >= kMaxValues) fail("more than " + std::to_string(kMaxValues) + " objects in data.pkl");
        values_.push_back(std::make_unique<Value>(kind));
        return values_.back().get();
    }

    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(what + " at byte " + std::to_string(pos_) + " of data.pkl");
    }
    unsigned char byte() {
        if (pos_ >= data_.size()) fail("truncated pickle");
        return static_cast<unsigned char>(data_[pos_++]);
    }
    std::uint64_t little(int n) {
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i) v |= std::uint64_t(byte()) << (8 * i);
        return v;
    }
    std::string take(std::uint64_t n) {
        if (n > data_.size() - pos_) fail("truncated pickle");
        std::string s = data_.substr(pos_, n);
        pos_ += n;
        return s;
    }
    std::string line() {
        const auto end = data_.find('\n', pos_);
        if (end == std::string::npos) fail("truncated pickle");
        std::string s = data_.substr(pos_, end - pos_);
        pos_ = end + 1;
        return s;
    }
    void push(Ref v) { stack_.push_back(std::move(v)); }
    Ref pop() {
        if (stack_.empty() || (!marks_.empty() && stack_.size() <= marks_.back())) fail("stack underflow");
        Ref v = stack_.back();
        stack_.pop_back();
        return v;
    }
    std::vector<Ref> popMark() {
        if (marks_.empty()) fail("no MARK");
        const std::size_t m = marks_.back();
        marks_.pop_back();
        std::vector<Ref> items(stack_.begin() + std::ptrdiff_t(m), stack_.end());
        stack_.resize(m);
        return items;
    }
    Ref sequence(Value::Kind kind, std::vector<Ref> items) {
        auto v = make(kind);
        v->items = std::move(items);
        return v;
    }
    Ref& top() {
        if (stack_.empty()) fail("empty stack");
        return stack_.back();
    }
    Ref text(std::string s) {
        auto v = make(Value::Kind::Text);
        v->text = std::move(s);
        return v;
    }
    Ref integer(std::int64_t i) {
        auto v = make(Value::Kind::Int);
        v->integer = i;
        return v;
    }
    Ref global(const std::string& module, const std::string& name) {
        auto v = make(Value::Kind::Global);
        v->text = module + "." + name;
        return v;
    }

    std::vector<std::int64_t> ints(const Ref& tuple) {
        std::vector<std::int64_t> out;
        for (const auto& i : tuple->items) {
            if (i->kind != Value::Kind::Int) fail("expected a tuple of ints");
            out.push_back(i->integer);
        }
        return out;
    }

    // BINPERSID ('storage', storage_type, key, location, numel): the bytes of data/<key>.
    Ref persistent(const Ref& pid) {
        if (pid->kind != Value::Kind::Tuple || pid->items.size() < 5 || pid->items[0]->text != "storage")
            fail("unsupported persistent id");
        auto v = make(Value::Kind::Storage);
        if (pid->items[4]->kind != Value::Kind::Int || pid->items[4]->integer < 0)
            fail("storage with a negative or missing element count");
        v->dtype = storageType(pid->items[1]->text);
        v->text = pid->items[2]->text;
        const std::int64_t numel = pid->items[4]->integer;
        auto it = storages_.find(v->text);
        if (it == storages_.end()) {
            const std::string record = "data/" + v->text;
            if (!zip_.hasRecord(record)) fail("missing record " + record);
            auto [ptr, size] = zip_.getRecord(record);
            // Divides rather than multiplies: a hostile count must not wrap to a small size.
            if (std::size_t(numel) > size / c10::elementSize(v->dtype))
                fail("record " + record + " is shorter than its storage");
            const std::size_t need = std::size_t(numel) * c10::elementSize(v->dtype);
            auto bytes = torch::empty({std::int64_t(need)}, torch::kUInt8);
            std::memcpy(bytes.data_ptr(), ptr.get(), need);
            it = storages_.emplace(v->text, bytes.view(v->dtype)).first;
        }
        v->tensor = it->second;
        return v;
    }

    Ref reduce(const Ref& callable, const Ref& args) {
        const std::string& name = callable->text;
        if (callable->kind == Value::Kind::Global && name == "torch._utils._rebuild_tensor_v2") {
            if (args->items.size() < 4 || args->items[0]->kind != Value::Kind::Storage) fail("bad _rebuild_tensor_v2");
            const auto& storage = args->items[0]->tensor;
            if (args->items[1]->kind != Value::Kind::Int) fail("bad _rebuild_tensor_v2 offset");
            const auto offset = args->items[1]->integer;
            auto sizes = ints(args->items[2]);
            auto strides = ints(args->items[3]);
            if (sizes.size() != strides.size()) fail("tensor sizes and strides differ in length");
            // Every term is bounded by the storage before it is added, so nothing can overflow.
            const std::int64_t numel = storage.numel();
            if (offset < 0 || offset > numel) fail("tensor offset outside its storage");
            std::int64_t last = offset;
            bool empty = false;
            for (std::size_t i = 0; i < sizes.size(); ++i) {
                if (sizes[i] < 0 || strides[i] < 0) fail("negative tensor size or stride");
                if (sizes[i] == 0) empty = true;
                if (sizes[i] > 1 && strides[i] > 0) {
                    if (sizes[i] - 1 > (numel - last) / strides[i]) fail("tensor reaches beyond its storage");
                    last += (sizes[i] - 1) * strides[i];
                }
            }
            if (!empty && last >= numel && !sizes.empty()) fail("tensor reaches beyond its storage");
            auto v = make(Value::Kind::Tensor);
            v->tensor = storage.as_strided(sizes, strides, offset);
            return v;
        }
        if (callable->kind == Value::Kind::Global && name == "torch._utils._rebuild_parameter") {
            if (args->items.empty()) fail("bad _rebuild_parameter");
            return args->items[0];
        }
        if (callable->kind == Value::Kind::Global && name == "collections.OrderedDict") return make(Value::Kind::Dict);
        auto v = make(Value::Kind::Object);  // anything else: opaque, never called
        v->text = name;
        return v;
    }

    void setItems(Ref& dict, std::vector<Ref> items) {
        if (dict->kind != Value::Kind::Dict) return;  // e.g. an opaque object's state: ignore
        for (auto& i : items) dict->items.push_back(std::move(i));
    }

    void step(unsigned char op) {
        switch (op) {
            case 0x80: byte(); break;     // PROTO
            case 0x95: little(8); break;  // FRAME
            case '(': marks_.push_back(stack_.size()); break;
            case '}': push(make(Value::Kind::Dict)); break;
            case ']': push(make(Value::Kind::List)); break;
            case ')': push(make(Value::Kind::Tuple)); break;
            case 0x8f: push(make(Value::Kind::List)); break;  // EMPTY_SET, as a list
            case 'd': push(sequence(Value::Kind::Dict, popMark())); break;
            case 'l': push(sequence(Value::Kind::List, popMark())); break;
            case 't': push(sequence(Value::Kind::Tuple, popMark())); break;
            case 0x91: push(sequence(Value::Kind::List, popMark())); break;  // FROZENSET
            case 0x85: {
                auto a = pop();
                push(sequence(Value::Kind::Tuple, {a}));
                break;
            }
            case 0x86: {
                auto b = pop();
                auto a = pop();
                push(sequence(Value::Kind::Tuple, {a, b}));
                break;
            }
            case 0x87: {
                auto c = pop();
                auto b = pop();
                auto a = pop();
                push(sequence(Value::Kind::Tuple, {a, b, c}));
                break;
            }
            case 'a': {
                auto v = pop();
                top()->items.push_back(v);
                break;
            }
            case 'e':
            case 0x90: {
                auto items = popMark();
                for (auto& i : items) top()->items.push_back(i);
                break;
            }
            case 's': {
                auto v = pop();
                auto k = pop();
                setItems(top(), {k, v});
                break;
            }
            case 'u': {
                auto items = popMark();
                setItems(top(), std::move(items));
                break;
            }
            case '0': pop(); break;
            case '1': popMark(); break;
            case '2': push(top()); break;
            case 'N': push(make(Value::Kind::None)); break;
            case 0x88:
            case 0x89: {
                auto v = make(Value::Kind::Bool);
                v->integer = op == 0x88;
                push(v);
                break;
            }
            case 'J': push(integer(std::int32_t(little(4)))); break;
            case 'K': push(integer(std::int64_t(little(1)))); break;
            case 'M': push(integer(std::int64_t(little(2)))); break;
            case 0x8a: {  // LONG1: little-endian two's complement
                const auto n = little(1);
                const auto bytes = take(n);
                if (n > 8) fail("integer too large");
                std::uint64_t u = 0;
                for (std::size_t i = 0; i < n; ++i) u |= std::uint64_t(static_cast<unsigned char>(bytes[i])) << (8 * i);
                if (n > 0 && n < 8 && (static_cast<unsigned char>(bytes[n - 1]) & 0x80))
                    u |= ~std::uint64_t(0) << (8 * n);
                push(integer(std::int64_t(u)));
                break;
            }
            case 'G': {
                std::uint64_t bits = 0;
                for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();  // big-endian
                auto v = make(Value::Kind::Float);
                std::memcpy(&v->real, &bits, 8);
                push(v);
                break;
            }
            case 'X': push(text(take(little(4)))); break;   // BINUNICODE
            case 0x8c: push(text(take(little(1)))); break;  // SHORT_BINUNICODE
            case 0x8d: push(text(take(little(8)))); break;  // BINUNICODE8
            case 'U':
            case 'C': push(text(take(little(1)))); break;  // SHORT_BINSTRING / BYTES
            case 'T':
            case 'B': push(text(take(little(4)))); break;   // BINSTRING / BINBYTES
            case 0x8e: push(text(take(little(8)))); break;  // BINBYTES8
            case 'c': {
                auto module = line();
                auto name = line();
                push(global(module, name));
                break;
            }
            case 0x93: {
                auto name = pop();
                auto module = pop();
                push(global(module->text, name->text));
                break;
            }
            case 'q': memo_[little(1)] = top(); break;
            case 'r': memo_[little(4)] = top(); break;
            case 0x94: memo_[memo_.size()] = top(); break;  // MEMOIZE
            case 'h':
            case 'j': {
                const auto key = little(op == 'h' ? 1 : 4);
                auto it = memo_.find(key);
                if (it == memo_.end()) fail("memo key missing");
                push(it->second);
                break;
            }
            case 'Q': {
                auto pid = pop();
                push(persistent(pid));
                break;
            }
            case 'R': {
                auto args = pop();
                auto callable = pop();
                push(reduce(callable, args));
                break;
            }
            case 0x81: {
                auto args = pop();
                auto cls = pop();
                push(reduce(cls, args));
                break;
            }                        // NEWOBJ
            case 'b': pop(); break;  // BUILD: state of an OrderedDict (_metadata) or an opaque object
            default:
                fail("unsupported pickle opcode 0x" + [op] {
                    const char* hex = "0123456789abcdef";
                    return std::string{hex[op >> 4], hex[op & 15]};
                }());
        }
    }
};

Ref lookup(const Ref& dict, const std::string& key) {
    for (std::size_t i = 0; i + 1 < dict->items.size(); i += 2)
        if (dict->items[i]->kind == Value::Kind::Text && dict->items[i]->text == key) return dict->items[i + 1];
    return nullptr;
}

}  // namespace

std::vector<std::pair<std::string, torch::Tensor>> readTorchStateDict(const std::string& path) {
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw Error(path, "cannot open");
        char magic[2] = {0, 0};
        in.read(magic, 2);
        if (magic[0] != 'P' || magic[1] != 'K')
            throw Error(path,
                        "not a zip-format torch.save file (re-save it with PyTorch >= 1.6, or use the "
                        "Hugging Face model.safetensors + config.json)");
    }
    checkZipRecordSizes(path);
    Ref root;
    // The machine owns every value: it lives until the tensors are copied out below.
    std::unique_ptr<caffe2::serialize::PyTorchStreamReader> zip;
    std::string pickle;
    std::unique_ptr<Machine> machine;
    try {
        zip = std::make_unique<caffe2::serialize::PyTorchStreamReader>(path);
        auto [ptr, size] = zip->getRecord("data.pkl");
        pickle.assign(static_cast<const char*>(ptr.get()), size);
        machine = std::make_unique<Machine>(pickle, *zip);
        root = machine->run();
    } catch (const parley::Error&) {
        throw;
    } catch (const std::exception& e) {
        std::string what = e.what();
        throw Error(path, "cannot read this torch.save file: " + what.substr(0, what.find('\n')));
    }
    if (root->kind == Value::Kind::Dict) {
        for (const char* nested : {"model", "state_dict", "model_state_dict"})
            if (auto inner = lookup(root, nested); inner && inner->kind == Value::Kind::Dict) {
                root = inner;
                break;
            }
    }
    if (root->kind != Value::Kind::Dict) throw Error(path, "is not a state dict (expected a dict of tensors)");
    std::vector<std::pair<std::string, torch::Tensor>> out;
    for (std::size_t i = 0; i + 1 < root->items.size(); i += 2)
        if (root->items[i]->kind == Value::Kind::Text && root->items[i + 1]->kind == Value::Kind::Tensor)
            out.emplace_back(root->items[i]->text, root->items[i + 1]->tensor);
    if (out.empty()) throw Error(path, "holds no tensors");
    return out;
}

}  // namespace parley::hubert
