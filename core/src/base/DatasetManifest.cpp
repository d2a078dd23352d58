#include "base/DatasetManifest.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "parley/base/Error.h"

namespace parley::datasets {
namespace {

using nlohmann::json;

void readRange(const std::string& path, const json& value, SubjectRange& range) {
    if (!value.is_array() || value.size() != 2 || !value[0].is_number_integer() || !value[1].is_number_integer())
        throw Error(path, "\"sentences\" must be [first, last] (two integers)");
    range.first = value[0].get<int>();
    range.last = value[1].get<int>();
}

// A split: [names], [{"subject": S, "sentences": [a, b]}], or {"subjects": [...], "sentences": [a, b]}.
std::vector<SubjectRange> readSplit(const std::string& path, const std::string& name, const json& value) {
    std::vector<SubjectRange> out;
    const std::string where = "split \"" + name + "\": ";
    if (value.is_object()) {
        SubjectRange shared;
        if (value.contains("sentences")) readRange(path, value["sentences"], shared);
        const json subjects = value.value("subjects", json::array());
        if (!subjects.is_array()) throw Error(path, where + "\"subjects\" must be a list of names");
        for (const json& s : subjects) {
            if (!s.is_string()) throw Error(path, where + "subject names must be strings");
            SubjectRange r = shared;
            r.subject = s.get<std::string>();
            out.push_back(r);
        }
        return out;
    }
    if (!value.is_array()) throw Error(path, where + "expected a list of subjects");
    for (const json& entry : value) {
        SubjectRange r;
        if (entry.is_string()) {
            r.subject = entry.get<std::string>();
        } else if (entry.is_object() && entry.contains("subject") && entry["subject"].is_string()) {
            r.subject = entry["subject"].get<std::string>();
            if (entry.contains("sentences")) readRange(path, entry["sentences"], r);
        } else {
            throw Error(path, where + "entries must be subject names or {\"subject\": ..., \"sentences\": [a, b]}");
        }
        out.push_back(r);
    }
    return out;
}

}  // namespace

DatasetManifest readManifest(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path, "cannot open for reading");
    json doc;
    try {
        doc = json::parse(in);
    } catch (const json::exception& e) {
        throw Error(path, std::string("not valid JSON (") + e.what() + ")");
    }
    if (!doc.is_object()) throw Error(path, "expected a JSON object");
    DatasetManifest manifest;
    if (doc.contains("fps")) {
        if (!doc["fps"].is_number() || doc["fps"].get<double>() <= 0)
            throw Error(path, "\"fps\" must be a positive number");
        manifest.fps = doc["fps"].get<double>();
    }
    if (doc.contains("splits")) {
        const json& splits = doc["splits"];
        if (!splits.is_object()) throw Error(path, "\"splits\" must be an object with train/val/test lists");
        SplitSpec spec;
        if (splits.contains("train")) spec.train = readSplit(path, "train", splits["train"]);
        if (splits.contains("val")) spec.val = readSplit(path, "val", splits["val"]);
        if (splits.contains("test")) spec.test = readSplit(path, "test", splits["test"]);
        spec.rule = "listed in " + path.substr(path.find_last_of('/') + 1);
        manifest.splits = std::move(spec);
    }
    return manifest;
}

}  // namespace parley::datasets
