#include "base/NumpyPickle.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/PickleReader.h"
#include "parley/base/ByteOrder.h"
#include "parley/base/Error.h"

namespace parley::pickle {
namespace {

constexpr std::uintmax_t kMaxPickleBytes = std::uintmax_t(4) << 30;  // far above any template file

bool isGlobal(const Value* v, std::initializer_list<const char*> names) {
    if (!v || v->kind != Kind::Global) return false;
    for (const char* n : names)
        if (v->text == n) return true;
    return false;
}

struct Context {
    const std::string& path;
    const std::string& where;
    [[noreturn]] void fail(const std::string& problem) const { throw Error(path, where + ": " + problem); }
};

// numpy.dtype('f8', False, True) with BUILD state (3, '<', ...).
void readDtype(const Context& ctx, const Value* dtype, NdArray& array) {
    if (!dtype || dtype->kind != Kind::Object || !isGlobal(dtype->callable, {"numpy.dtype"}) || !dtype->arguments ||
        dtype->arguments->items.empty() || !dtype->arguments->items[0]->isText())
        ctx.fail("array has no readable dtype");
    const std::string code = dtype->arguments->items[0]->text;
    if (code.size() < 2) ctx.fail("unsupported dtype '" + code + "'");
    array.kind = code[0];
    array.itemSize = std::atoi(code.c_str() + 1);
    const bool known = (array.kind == 'f' && (array.itemSize == 4 || array.itemSize == 8)) ||
                       ((array.kind == 'i' || array.kind == 'u') &&
                        (array.itemSize == 1 || array.itemSize == 2 || array.itemSize == 4 || array.itemSize == 8)) ||
                       (array.kind == 'b' && array.itemSize == 1);
    if (!known) ctx.fail("unsupported dtype '" + code + "' (numeric arrays only)");
    array.bigEndian = false;
    const Value* state = dtype->state;
    if (state && state->kind == Kind::Tuple && state->items.size() >= 2 && state->items[1]->isText())
        array.bigEndian = state->items[1]->text == ">";
    if (state && state->kind == Kind::Tuple && state->items.size() >= 4 && state->items[3]->kind != Kind::None)
        ctx.fail("structured dtypes are not supported");
}

void readShape(const Context& ctx, const Value* shape, NdArray& array) {
    if (!shape || shape->kind != Kind::Tuple) ctx.fail("array shape is not a tuple");
    for (const Value* d : shape->items) {
        if (d->kind != Kind::Int || d->integer < 0 || d->integer > (std::int64_t(1) << 40))
            ctx.fail("array shape has an invalid dimension");
        array.shape.push_back(static_cast<std::size_t>(d->integer));
    }
}

void checkSize(const Context& ctx, const NdArray& array) {
    std::size_t count = 1;
    for (std::size_t d : array.shape) {
        if (d != 0 && count > (std::size_t(1) << 40) / d) ctx.fail("array is implausibly large");
        count *= d;
    }
    if (count * std::size_t(array.itemSize) != array.bytes.size())
        ctx.fail("array data holds " + std::to_string(array.bytes.size()) + " bytes but shape " + array.shapeText() +
                 " of " + array.dtypeName() + " needs " + std::to_string(count * std::size_t(array.itemSize)));
}

// Storage offset (in elements) of C-order element `index`.
std::size_t storageIndex(const NdArray& a, std::size_t index) {
    if (!a.fortranOrder || a.shape.size() < 2) return index;
    std::size_t offset = 0, stride = 1;
    std::vector<std::size_t> coords(a.shape.size());
    for (std::size_t d = a.shape.size(); d-- > 0;) {
        coords[d] = index % a.shape[d];
        index /= a.shape[d];
    }
    for (std::size_t d = 0; d < a.shape.size(); ++d) {
        offset += coords[d] * stride;
        stride *= a.shape[d];
    }
    return offset;
}

template <typename Out>
std::vector<Out> convert(const NdArray& a) {
    const std::size_t n = a.count();
    std::vector<Out> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const char* p = a.bytes.data() + storageIndex(a, i) * std::size_t(a.itemSize);
        switch (a.kind) {
            case 'f':
                out[i] = a.itemSize == 4 ? Out(bytes::load<float>(p, a.bigEndian))
                                         : Out(bytes::load<double>(p, a.bigEndian));
                break;
            case 'b': out[i] = Out(p[0] != 0); break;
            case 'i':
                switch (a.itemSize) {
                    case 1: out[i] = Out(bytes::load<std::int8_t>(p, a.bigEndian)); break;
                    case 2: out[i] = Out(bytes::load<std::int16_t>(p, a.bigEndian)); break;
                    case 4: out[i] = Out(bytes::load<std::int32_t>(p, a.bigEndian)); break;
                    default: out[i] = Out(bytes::load<std::int64_t>(p, a.bigEndian)); break;
                }
                break;
            default:
                switch (a.itemSize) {
                    case 1: out[i] = Out(bytes::load<std::uint8_t>(p, a.bigEndian)); break;
                    case 2: out[i] = Out(bytes::load<std::uint16_t>(p, a.bigEndian)); break;
                    case 4: out[i] = Out(bytes::load<std::uint32_t>(p, a.bigEndian)); break;
                    default: out[i] = Out(bytes::load<std::uint64_t>(p, a.bigEndian)); break;
                }
        }
    }
    return out;
}

}  // namespace

std::size_t NdArray::count() const {
    std::size_t n = 1;
    for (std::size_t d : shape) n *= d;
    return n;
}

std::string NdArray::dtypeName() const {
    const char* base = kind == 'f' ? "float" : kind == 'i' ? "int" : kind == 'u' ? "uint" : "bool";
    return kind == 'b' ? "bool" : base + std::to_string(itemSize * 8);
}

std::string NdArray::shapeText() const {
    std::string s = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + (shape.size() == 1 ? ",)" : ")");
}

std::vector<double> NdArray::toDoubles() const { return convert<double>(*this); }

std::vector<std::int64_t> NdArray::toIntegers() const {
    if (kind == 'f') throw Error("toIntegers: " + dtypeName() + " array is not integral");
    return convert<std::int64_t>(*this);
}

NdArray toNdArray(const std::string& path, const std::string& context, const Value& value) {
    const Context ctx{path, context};
    NdArray array;
    if (value.kind == Kind::Object &&
        isGlobal(value.callable, {"numpy.core.multiarray._reconstruct", "numpy._core.multiarray._reconstruct"})) {
        const Value* args = value.arguments;
        if (!args || args->items.empty() || !isGlobal(args->items[0], {"numpy.ndarray"}))
            ctx.fail("expected a plain numpy ndarray, found " +
                     (args && !args->items.empty() ? describe(*args->items[0]) : std::string("an unknown array type")));
        const Value* state = value.state;
        if (!state || state->kind != Kind::Tuple || (state->items.size() != 5 && state->items.size() != 4))
            ctx.fail("numpy array without its data (no __setstate__ tuple)");
        const std::size_t base = state->items.size() == 5 ? 1 : 0;  // (version, shape, dtype, fortran, data)
        readShape(ctx, state->items[base], array);
        readDtype(ctx, state->items[base + 1], array);
        const Value* fortran = state->items[base + 2];
        array.fortranOrder =
            (fortran->kind == Kind::Bool && fortran->boolean) || (fortran->kind == Kind::Int && fortran->integer);
        const Value* data = state->items[base + 3];
        if (data->kind == Kind::List) ctx.fail("object arrays are not supported");
        if (!data->isText()) ctx.fail("numpy array data is a " + describe(*data) + ", not bytes");
        array.bytes = data->text;
    } else if (value.kind == Kind::Object &&
               isGlobal(value.callable, {"numpy.core.numeric._frombuffer", "numpy._core.numeric._frombuffer"})) {
        const Value* args = value.arguments;  // (buffer, dtype, shape, order)
        if (!args || args->items.size() != 4 || !args->items[0]->isText() || !args->items[3]->isText())
            ctx.fail("malformed numpy _frombuffer call");
        readDtype(ctx, args->items[1], array);
        readShape(ctx, args->items[2], array);
        array.fortranOrder = args->items[3]->text == "F";
        array.bytes = args->items[0]->text;
    } else {
        ctx.fail("expected a numpy array, found " + describe(value));
    }
    checkSize(ctx, array);
    return array;
}

std::vector<std::pair<std::string, NdArray>> readArrayDict(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size > kMaxPickleBytes) throw Error(path, "file is too large to be a pickle of templates or masks");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();

    Arena arena;
    const Value* root = parse(path, bytes, arena);
    if (root->kind != Kind::Dict) throw Error(path, "expected a dict of numpy arrays, found " + describe(*root));
    std::vector<std::pair<std::string, NdArray>> result;
    // Memoised data may be shared by many keys; each key copies it, so a small file naming one big
    // array a million times would copy it a million times. Real files store every array once.
    const std::size_t maxDecoded = std::max<std::size_t>(4 * bytes.size(), std::size_t(16) << 20);
    std::size_t decoded = 0;
    for (std::size_t i = 0; i + 1 < root->items.size(); i += 2) {
        const Value* key = root->items[i];
        if (!key->isText()) throw Error(path, "expected a dict with string keys, found a " + describe(*key) + " key");
        NdArray array = toNdArray(path, "key '" + key->text + "'", *root->items[i + 1]);
        decoded += array.bytes.size();
        if (decoded > maxDecoded)
            throw Error(path, "arrays decode to more than " + std::to_string(maxDecoded) + " bytes from a file of " +
                                  std::to_string(bytes.size()) +
                                  " (the same data referenced over and over: corrupt or hostile)");
        // A repeated key replaces the earlier value, as it does when Python loads the dict.
        auto same = std::find_if(result.begin(), result.end(), [&](const auto& e) { return e.first == key->text; });
        if (same != result.end()) same->second = std::move(array);
        else result.emplace_back(key->text, std::move(array));
    }
    return result;
}

}  // namespace parley::pickle
