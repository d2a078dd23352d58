// The weights table in CSV and JSON. Values are written with 9 significant digits, enough to
// read back the same float, so an unedited table round-trips exactly.
#include "parley/base/WeightsTable.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"

namespace parley {
namespace {

std::string extensionOf(const std::string& path) {
    const auto dot = path.rfind('.');
    const auto slash = path.find_last_of("/\\");
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open weights table");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    for (char c : line) {
        if (c == ',' || c == ';' || c == '\t') {
            cells.push_back(cell);
            cell.clear();
        } else if (c != '\r' && c != '"') {
            cell += c;
        }
    }
    cells.push_back(cell);
    for (auto& s : cells) {  // trim spaces some spreadsheets add
        const auto b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
        s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    }
    return cells;
}

// Evenly spaced times give the rate; anything else keeps the fallback (frames are relabelled,
// never resampled, as in `convert --fps`).
double rateFromTimes(const std::string& path, const std::vector<double>& times, double fallback) {
    if (times.size() < 2) return fallback;
    const double span = times.back() - times.front();
    if (!(span > 0)) return fallback;
    const double step = span / double(times.size() - 1);
    for (std::size_t i = 1; i < times.size(); ++i)
        if (std::abs(times[i] - times[i - 1] - step) > 0.01 * step) return fallback;
    const double fps = 1.0 / step;
    const double rounded = std::round(fps * 1000.0) / 1000.0;  // 29.97 stays 29.97, 30.0000001 becomes 30
    // Steps of thousands of seconds would round to 0 fps, which every consumer divides by.
    if (!(rounded > 0) || !std::isfinite(rounded))
        throw Error(path, "the time column's step of " + number(step) + " s gives no usable frame rate");
    return rounded;
}

BlendShapeWeights readCsv(const std::string& path, double fallbackFps) {
    std::istringstream in(readAll(path));
    std::string line;
    std::size_t lineNo = 0;
    BlendShapeWeights w;
    std::vector<double> times;
    bool header = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.find_first_not_of(" \r\t") == std::string::npos || line[0] == '#') continue;
        auto cells = splitCsvLine(line);
        if (!header) {
            if (cells.empty() || cells[0] != "time")
                throw Error(path, "line " + std::to_string(lineNo) + ": the header must start with 'time'");
            w.names.assign(cells.begin() + 1, cells.end());
            header = true;
            continue;
        }
        if (cells.size() != w.names.size() + 1)
            throw Error(path, "line " + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                                  " cells, the header has " + std::to_string(w.names.size() + 1));
        for (std::size_t k = 0; k < cells.size(); ++k) {
            char* end = nullptr;
            const double v = std::strtod(cells[k].c_str(), &end);
            if (cells[k].empty() || !end || *end != '\0' || !std::isfinite(v))
                throw Error(path, "line " + std::to_string(lineNo) + ": not a number: '" + cells[k] + "'");
            if (k > 0 && !(std::abs(v) <= double(std::numeric_limits<float>::max())))
                throw Error(path,
                            "line " + std::to_string(lineNo) + ": weight '" + cells[k] + "' is beyond a float's range");
            if (k == 0) times.push_back(v);
            else w.values.push_back(float(v));
        }
        ++w.frames;
    }
    if (!header) throw Error(path, "empty weights table");
    w.fps = rateFromTimes(path, times, fallbackFps);
    return w;
}

BlendShapeWeights readJson(const std::string& path, double fallbackFps) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(readAll(path));
    } catch (const nlohmann::json::exception& e) {
        throw Error(path, std::string("not valid JSON: ") + e.what());
    }
    try {
        BlendShapeWeights w;
        const auto& elements = j.at("elements");
        std::vector<std::vector<float>> columns;
        for (const auto& e : elements) {
            w.names.push_back(e.at("name").get<std::string>());
            // Read as doubles: 1e300 cast to float is undefined (in practice inf), so range-check first.
            const auto weights = e.at("weights").get<std::vector<double>>();
            for (std::size_t t = 0; t < weights.size(); ++t)
                if (!(std::abs(weights[t]) <= double(std::numeric_limits<float>::max())))
                    throw Error(path, "element '" + w.names.back() + "' weight " + std::to_string(t) + " (" +
                                          number(weights[t]) + ") is not a finite float");
            columns.emplace_back(weights.begin(), weights.end());
        }
        std::vector<double> times = j.contains("time") ? j["time"].get<std::vector<double>>() : std::vector<double>{};
        w.frames = columns.empty() ? times.size() : columns[0].size();
        for (std::size_t c = 0; c < columns.size(); ++c)
            if (columns[c].size() != w.frames)
                throw Error(path, "element '" + w.names[c] + "' has " + std::to_string(columns[c].size()) +
                                      " weights, '" + w.names[0] + "' " + std::to_string(w.frames));
        if (!times.empty() && times.size() != w.frames)
            throw Error(path, "'time' has " + std::to_string(times.size()) + " entries for " +
                                  std::to_string(w.frames) + " frames");
        w.values.resize(w.frames * w.names.size());
        for (std::size_t t = 0; t < w.frames; ++t)
            for (std::size_t c = 0; c < columns.size(); ++c) w.values[t * columns.size() + c] = columns[c][t];
        w.fps = j.contains("fps") ? j["fps"].get<double>() : rateFromTimes(path, times, fallbackFps);
        if (!(w.fps > 0) || !std::isfinite(w.fps)) throw Error(path, "'fps' must be a positive number");
        return w;
    } catch (const nlohmann::json::exception& e) {
        throw Error(path, std::string("not a weights table: ") + e.what());
    }
}

// "e34_lips" -> 34; -1 when the name does not start with e<digits>.
long elementIndexOf(const std::string& name) {
    if (name.size() < 2 || name[0] != 'e' || !std::isdigit(static_cast<unsigned char>(name[1]))) return -1;
    std::size_t i = 1;
    long v = 0;
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])) && v < 1000000)
        v = v * 10 + (name[i++] - '0');
    if (i < name.size() && name[i] != '_') return -1;
    return v;
}

}  // namespace

bool isWeightsTablePath(const std::string& path) {
    const auto ext = extensionOf(path);
    return ext == "csv" || ext == "json";
}

void writeWeightsTable(const std::string& path, const BlendShapeWeights& w, const std::string& audio) {
    const auto ext = extensionOf(path);
    const std::size_t C = w.count();
    if (w.values.size() != w.frames * C) throw Error(path, "weights table: values and frame count disagree");
    std::string text;
    if (ext == "csv") {
        text = "time";
        for (const auto& n : w.names) text += "," + n;
        text += "\n";
        for (std::size_t t = 0; t < w.frames; ++t) {
            text += number(double(t) / w.fps);
            for (std::size_t c = 0; c < C; ++c) text += "," + number(w.values[t * C + c]);
            text += "\n";
        }
    } else if (ext == "json") {
        nlohmann::json j;
        j["fps"] = w.fps;
        if (!audio.empty()) j["audio"] = audio;
        std::vector<double> times(w.frames);
        for (std::size_t t = 0; t < w.frames; ++t) times[t] = double(t) / w.fps;
        j["time"] = times;
        j["elements"] = nlohmann::json::array();
        std::vector<float> column(w.frames);
        for (std::size_t c = 0; c < C; ++c) {
            for (std::size_t t = 0; t < w.frames; ++t) column[t] = w.values[t * C + c];
            j["elements"].push_back({{"name", w.names[c]}, {"weights", column}});
        }
        text = j.dump() + "\n";
    } else {
        throw Error(path, "a weights table is .csv or .json");
    }
    writeFileAtomically(path, text);
}

BlendShapeWeights readWeightsTable(const std::string& path, double fallbackFps) {
    const auto ext = extensionOf(path);
    if (ext == "csv") return readCsv(path, fallbackFps);
    if (ext == "json") return readJson(path, fallbackFps);
    throw Error(path, "a weights table is .csv or .json");
}

BlendShapeWeights matchWeightColumns(const BlendShapeWeights& table, const std::vector<std::string>& names,
                                     std::vector<std::string>* missing) {
    std::vector<long> columnOf(names.size(), -1);
    for (std::size_t k = 0; k < table.names.size(); ++k) {
        long target = -1;
        const auto exact = std::find(names.begin(), names.end(), table.names[k]);
        if (exact != names.end()) {
            target = long(exact - names.begin());
        } else {
            const long index = elementIndexOf(table.names[k]);
            if (index >= 0 && std::size_t(index) < names.size()) target = index;
        }
        if (target < 0)
            throw Error("weights table: column '" + table.names[k] + "' matches no element of the model (" +
                        std::to_string(names.size()) + " elements, e0 to e" + std::to_string(names.size() - 1) + ")");
        if (columnOf[std::size_t(target)] >= 0)
            throw Error("weights table: columns '" + table.names[std::size_t(columnOf[std::size_t(target)])] +
                        "' and '" + table.names[k] + "' both drive element " + std::to_string(target));
        columnOf[std::size_t(target)] = long(k);
    }
    BlendShapeWeights out;
    out.names = names;
    out.frames = table.frames;
    out.fps = table.fps;
    out.values.assign(table.frames * names.size(), 0.f);
    for (std::size_t c = 0; c < names.size(); ++c) {
        if (columnOf[c] < 0) {
            if (missing) missing->push_back(names[c]);
            continue;
        }
        for (std::size_t t = 0; t < table.frames; ++t)
            out.values[t * names.size() + c] = table.values[t * table.count() + std::size_t(columnOf[c])];
    }
    return out;
}

}  // namespace parley
