#include "parley/speech/LipMetricsTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "parley/base/AtomicFile.h"

namespace parley::speech {

namespace {

std::string rateCell(const RateMetric& m) {
    if (!m.count) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f%% (%zu/%zu)", 100.0 * m.rate(), m.hits, m.count);
    return buf;
}

std::string numberCell(double v, bool percent) {
    if (!std::isfinite(v)) return "-";
    char buf[32];
    if (percent) std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * v);
    else std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

// With the number of silent frames measured: a figure from a handful of frames says little.
std::string silenceCell(double v, std::size_t frames) {
    if (!std::isfinite(v)) return "-";
    return numberCell(v, true) + " (" + std::to_string(frames) + " fr)";
}

std::vector<std::string> cells(const LipMetricsRow& row) {
    const LipMetricsReport& r = row.report;
    return {row.name,
            rateCell(r.bilabialClosure),
            rateCell(r.closedElsewhere),
            rateCell(r.labiodentalContact),
            rateCell(r.rounding),
            rateCell(r.openVowelAperture),
            numberCell(r.envelopeCorrelation, false),
            silenceCell(r.silenceLipOpening, r.silentFrames),
            silenceCell(r.silenceJawOpening, r.silentFrames)};
}

nlohmann::ordered_json number(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

nlohmann::ordered_json rate(const RateMetric& m) {
    return {{"hits", m.hits}, {"count", m.count}, {"rate", number(m.rate())}};
}

nlohmann::ordered_json rowJson(const LipMetricsRow& row) {
    const LipMetricsReport& r = row.report;
    return {{"name", row.name},
            {"clips", r.clips},
            {"frames", r.frames},
            {"speechFrames", r.speechFrames},
            {"silentFrames", r.silentFrames},
            {"gapRange", number(r.gapRange)},
            {"bilabialClosure", rate(r.bilabialClosure)},
            {"closedElsewhere", rate(r.closedElsewhere)},
            {"labiodentalContact", rate(r.labiodentalContact)},
            {"rounding", rate(r.rounding)},
            {"openVowelAperture", rate(r.openVowelAperture)},
            {"envelopeCorrelation", number(r.envelopeCorrelation)},
            {"silenceLipOpening", number(r.silenceLipOpening)},
            {"silenceJawOpening", number(r.silenceJawOpening)}};
}

}  // namespace

std::string formatLipMetricsTable(const std::vector<LipMetricsRow>& rows, bool markdown) {
    const std::vector<std::string> heads = {
        "clip",        "p b m closed",      "lips shut elsewhere",  "f v contact",        "uw w ow round",
        "open vowels", "r(lips, loudness)", "lips open in silence", "jaw open in silence"};
    std::vector<std::vector<std::string>> table = {heads};
    for (const auto& row : rows) table.push_back(cells(row));
    std::ostringstream o;
    if (markdown) {
        for (std::size_t i = 0; i < table.size(); ++i) {
            o << "|";
            for (const auto& c : table[i]) o << " " << c << " |";
            o << "\n";
            if (i == 0) {
                o << "|";
                for (std::size_t k = 0; k < heads.size(); ++k) o << (k ? "---:|" : "---|");
                o << "\n";
            }
        }
        return o.str();
    }
    std::vector<std::size_t> width(heads.size(), 0);
    for (const auto& r : table)
        for (std::size_t k = 0; k < r.size(); ++k) width[k] = std::max(width[k], r[k].size());
    for (const auto& r : table) {
        for (std::size_t k = 0; k < r.size(); ++k) {
            const std::string pad(width[k] - r[k].size(), ' ');
            o << (k ? "  " + pad + r[k] : r[k] + pad);  // names left, numbers right
        }
        o << "\n";
    }
    return o.str();
}

void writeLipMetricsJson(const std::string& path, const std::vector<std::pair<std::string, std::string>>& info,
                         const std::vector<LipMetricsRow>& rows, const std::vector<LipMetricsRow>& clips) {
    nlohmann::ordered_json out;
    nlohmann::ordered_json infoJson = nlohmann::ordered_json::object();
    for (const auto& [key, value] : info) infoJson[key] = value;
    out["info"] = infoJson;
    out["rows"] = nlohmann::ordered_json::array();
    for (const auto& r : rows) out["rows"].push_back(rowJson(r));
    out["clips"] = nlohmann::ordered_json::array();
    for (const auto& c : clips) out["clips"].push_back(rowJson(c));
    writeFileAtomically(path, out.dump(2) + "\n");
}

}  // namespace parley::speech
