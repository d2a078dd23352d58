// Evaluation through the public Animator API only: what the table measures is exactly what a
// user gets from `parley-cli animate`.
#include "parley/model/Evaluation.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "model/Regions.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"
#include "parley/model/Trainer.h"

namespace parley::model {

namespace {

const char* splitName(Split s) { return s == Split::Train ? "train" : s == Split::Val ? "val" : "test"; }

// The style reference of a clip: another clip of the same speaker, training split first.
const ClipRef* styleReferenceFor(const Dataset& data, const ClipRef& clip, Split split, const std::string& mode) {
    if (mode == "target") return &clip;
    for (Split s : {Split::Train, split})
        for (const auto& c : data.splits().get(s))
            if (c.subject == clip.subject && c.sentence != clip.sentence) return &c;
    return nullptr;
}

}  // namespace

EvalReport evaluate(const EvalOptions& o, const Progress& progress) {
    if (o.models.empty()) throw Error("eval: no model given");
    if (o.styleReference != "other" && o.styleReference != "target")
        throw Error("eval: style reference must be 'other' or 'target', not '" + o.styleReference + "'");
    setComputeThreads(o.threads);
    const Dataset data = Dataset::open(o.dataDir);
    const auto& clips = data.splits().get(o.split);
    if (clips.empty()) throw Error(o.dataDir, std::string("the ") + splitName(o.split) + " split is empty");
    EvalReport report;
    report.splitName = splitName(o.split);
    report.clips = clips.size();
    const RegionSet regions = regionsOf(data, &report.notes);

    std::vector<std::unique_ptr<Animator>> animators;
    for (const auto& m : o.models) {
        animators.push_back(std::make_unique<Animator>(m, o.hubertWeights, o.device));
        animators.back()->checkTopology(data.templateOf(clips.front().subject));
        if (std::abs(animators.back()->info().fps - data.fps()) > 1e-6)
            throw Error(m, "model runs at " + std::to_string(animators.back()->info().fps) + " fps, the dataset at " +
                               std::to_string(data.fps()));
    }
    std::vector<MetricAccumulator> acc(animators.size() + (o.baselines ? 2 : 0), MetricAccumulator(regions));
    std::map<std::string, VertexSequence> styleCache;
    std::size_t fallbacks = 0;

    for (std::size_t i = 0; i < clips.size(); ++i) {
        progress.checkCancelled();
        const ClipRef& clip = clips[i];
        const VertexSequence gt = data.loadVertices(clip);
        const Mesh& templ = data.templateOf(clip.subject);
        const AudioClip audio = loadAudio(clip.audioPath);
        const ClipRef* ref = styleReferenceFor(data, clip, o.split, o.styleReference);
        if (!ref) {
            ref = &clip;  // a speaker with a single clip: nothing else to take the style from
            ++fallbacks;
        }
        const VertexSequence styleClip = ref == &clip ? gt : data.loadVertices(*ref);
        for (std::size_t m = 0; m < animators.size(); ++m) {
            const Animator& a = *animators[m];
            const StyleStats style = a.styleOf(styleClip, templ);
            auto features = a.encodeAudio(audio);
            acc[m].add(a.decode(features, style, templ), gt, templ.positions);
            if (m == 0 && o.baselines) {
                // No audio: silence of the same length through the same network and style.
                AudioClip silence = audio;
                std::fill(silence.mono16k.begin(), silence.mono16k.end(), 0.f);
                acc[animators.size() + 1].add(a.decode(a.encodeAudio(silence), style, templ), gt, templ.positions);
            }
        }
        if (o.baselines) {
            VertexSequence still(gt.frames, gt.vertices, gt.fps);
            for (std::size_t f = 0; f < gt.frames; ++f)
                std::copy(templ.positions.begin(), templ.positions.end(), still.frame(f));
            acc[animators.size()].add(still, gt, templ.positions);
        }
        progress.report(double(i + 1) / clips.size(), "evaluating " + clip.subject + " " + clip.sentence);
    }
    // Rows are named by file name, or by the path as given when two file names coincide.
    std::vector<std::string> names;
    for (const auto& m : o.models) names.push_back(std::filesystem::path(m).filename().string());
    for (std::size_t a = 0; a < names.size(); ++a)
        for (std::size_t b = 0; b < names.size(); ++b)
            if (a != b &&
                std::filesystem::path(o.models[a]).filename() == std::filesystem::path(o.models[b]).filename())
                names[a] = o.models[a];
    for (std::size_t m = 0; m < animators.size(); ++m) report.rows.push_back({names[m], acc[m].result()});
    if (o.baselines) {
        report.rows.push_back({"static template", acc[animators.size()].result()});
        report.rows.push_back({"no audio (" + names[0] + ")", acc[animators.size() + 1].result()});
    }
    if (fallbacks > 0)
        report.notes += (report.notes.empty() ? "" : "; ") + std::to_string(fallbacks) +
                        " clips had no other clip of their speaker and used themselves as style reference";
    return report;
}

std::string formatEvalTable(const EvalReport& r, bool markdown) {
    std::ostringstream o;
    char buf[256];
    std::size_t width = 10;
    for (const auto& row : r.rows) width = std::max(width, row.name.size());
    const char* heads[] = {"L_max^lip", "L_mean^lip", "L_mean^upper", "L_mean^face", "F-DTW", "LVE", "FDD"};
    if (markdown) {
        o << "| model |";
        for (auto h : heads) o << " " << h << " |";
        o << "\n|---|";
        for (std::size_t i = 0; i < 7; ++i) o << "---|";
        o << "\n";
    } else {
        o << std::string(width, ' ');
        for (auto h : heads) {
            std::snprintf(buf, sizeof buf, " %13s", h);
            o << buf;
        }
        o << "\n";
    }
    for (const auto& row : r.rows) {
        const MetricRow& m = row.metrics;
        const double v[] = {m.lipMax, m.lipMean, m.upperMean, m.faceMean, m.fdtw, m.lve, m.fdd};
        if (markdown) {
            o << "| " << row.name << " |";
            for (double x : v) {
                std::snprintf(buf, sizeof buf, " %.4e |", x);
                o << buf;
            }
        } else {
            o << row.name << std::string(width - row.name.size(), ' ');
            for (double x : v) {
                std::snprintf(buf, sizeof buf, " %13.4e", x);
                o << buf;
            }
        }
        o << "\n";
    }
    return o.str();
}

}  // namespace parley::model
