#include "parley/synth/FaceRig.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "FaceRegions.h"
#include "parley/base/Error.h"

namespace parley::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The linear controls, in the order of FaceRig::fields_.
// clang-format off
enum LinearControl { kRound, kStretch, kPressShape, kTuck, kUpperRaise, kSmile, kBrowRaise, kBrowFrown, kPuff, kLinearCount };
// clang-format on

double gauss(const Vec3& d, double sigma) { return std::exp(-dot(d, d) / (2 * sigma * sigma)); }

// Smooth clamp of x into [lo, hi] (soft edges of width k), so folded eyeball rows stay distinct.
double softClamp(double x, double lo, double hi, double k) {
    auto smin = [k](double a, double b) {
        const double h = std::max(k - std::abs(a - b), 0.0) / k;
        return std::min(a, b) - h * h * k * 0.25;
    };
    if (hi <= lo) return 0.5 * (lo + hi);
    return -smin(-smin(x, hi), -lo);
}

Vec3 rotateX(const Vec3& p, const Vec3& centre, double angle) {
    const Vec3 q = p - centre;
    const double c = std::cos(angle), s = std::sin(angle);
    return centre + Vec3{q.x, q.y * c - q.z * s, q.y * s + q.z * c};
}

double elevation(const Vec3& p, const Vec3& centre) { return std::atan2(p.y - centre.y, p.z - centre.z); }

}  // namespace

// clang-format off
const std::vector<std::pair<const char*, double RigControls::*>>& RigControls::fields() {
    static const std::vector<std::pair<const char*, double RigControls::*>> table = {
        {"jawOpen", &RigControls::jawOpen},         {"lipRound", &RigControls::lipRound},
        {"lipStretch", &RigControls::lipStretch},   {"lipPress", &RigControls::lipPress},
        {"lowerLipTuck", &RigControls::lowerLipTuck}, {"upperLipRaise", &RigControls::upperLipRaise},
        {"smile", &RigControls::smile},             {"browRaise", &RigControls::browRaise},
        {"browFrown", &RigControls::browFrown},     {"blinkLeft", &RigControls::blinkLeft},
        {"blinkRight", &RigControls::blinkRight},   {"cheekPuff", &RigControls::cheekPuff},
        {"mouthAsymmetry", &RigControls::mouthAsymmetry}, {"jawSideways", &RigControls::jawSideways}};
    return table;
}
// clang-format on

RigControls parseRigControls(const std::string& text) {
    RigControls controls;
    std::istringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (item.empty()) continue;
        const auto eq = item.find('=');
        const std::string name = item.substr(0, eq);
        const auto& table = RigControls::fields();
        const auto it = std::find_if(table.begin(), table.end(), [&](const auto& f) { return name == f.first; });
        if (it == table.end()) throw Error("unknown rig control '" + name + "'");
        char* end = nullptr;
        const std::string value = eq == std::string::npos ? "1" : item.substr(eq + 1);
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0')
            throw Error("rig control " + name + " expects a number, got '" + value + "'");
        controls.*(it->second) = v;
    }
    return controls;
}

FaceRig::FaceRig(const HeadModel& head) : head_(head) {
    buildFields();
    buildClosure();
    buildLids();
}

void FaceRig::buildFields() {
    const HeadModel& h = head_;
    const std::size_t n = h.rest.size();
    fields_.assign(kLinearCount, Field{});
    for (int k : {kRound, kStretch, kTuck, kUpperRaise, kSmile}) fields_[k].sided = true;
    jawWeight_.assign(n, 0.0);
    side_.assign(n, 0.0);
    const Vec3 corner = h.mouthCorner;
    const double cx = corner.x;
    // The mandible's lower border, from under the chin back to the jaw angle.
    const Vec3 chinBase{0, h.chin.y, h.chin.z - 1.2}, jawAngle{0, h.chin.y + 3.0, 0.3};
    const Vec3 border = normalize(jawAngle - chinBase);
    for (std::uint32_t v = 0; v < n; ++v) {
        const VertexInfo& info = h.info[v];
        // The oral cavity moves with its column's lip margin under the lip shapes, so they never
        // fold the cavity wall through the lips.
        const bool cavity = info.part == VertexPart::MouthCavity;
        const Vec3& p = cavity ? h.rest[h.upperLip[info.mouthColumn]] : h.rest[v];
        side_[v] = std::tanh(p.x / 1.2);
        if (info.part == VertexPart::Eyeball) continue;
        const double up = info.upperness;
        const double lipSign = 2.0 * up - 1.0;  // +1 upper lip, -1 lower lip
        const double rx = std::min(1.0, std::abs(p.x) / cx);
        const double wl = perioralWeight(h, p);
        const double wv = vermilionWeight(h, p);
        const double sx = p.x >= 0 ? 1.0 : -1.0;
        const Vec3 sideCorner{sx * corner.x, corner.y, corner.z};
        const Vec3 sideCheek{sx * h.cheek.x, h.cheek.y, h.cheek.z};
        auto put = [&](int k, const Vec3& d) {
            if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) < 1e-6) return;
            fields_[k].vertex.push_back(v);
            fields_[k].offset.push_back(d);
        };
        // Lips: rounding pulls the corners in and pushes the lips forward, opening a small "O".
        put(kRound, Vec3{-0.42 * p.x, 0.16 * lipSign * (1 - rx * rx), 0.75 * (1 - 0.45 * rx * rx)} * wl);
        put(kStretch, Vec3{0.3 * p.x, -0.03 * lipSign, -0.22} * wl);
        put(kPressShape, Vec3{0, -0.04 * lipSign, -0.12} * wv +
                             Vec3{0, 0.15, 0.05} * gauss(p - Vec3{0, h.chin.y + 1.6, h.chin.z}, 1.2));
        put(kTuck, Vec3{0, 0.32, -0.6} * (wl * (1 - up) * (1 - smoothstep(0.6, 1.6, h.mouthCenter.y - p.y))));
        put(kUpperRaise, Vec3{0, 0.36 * (1 - 0.6 * rx * rx), 0.06} * (wl * up));
        // Smile: corners up, back and out; cheeks lift; the lower lids bunch up a little.
        Vec3 smile = Vec3{std::tanh(p.x / 0.6) * 0.45, 0.45, -0.3} * gauss(p - sideCorner, 1.5);
        smile += Vec3{0, 0.25, 0.12} * gauss(p - (sideCheek + Vec3{0, 1.2, 0.3}), 1.6);
        if (info.eye != 0 && info.row > h.eyeRow && info.row <= h.eyeRow + 3) smile += Vec3{0, 0.08, 0};
        put(kSmile, smile);
        const double wb = browRegionWeight(h, p);
        put(kBrowRaise, Vec3{0, 0.5, 0.03} * wb);
        const double inner = std::exp(-std::pow(std::abs(p.x) - 1.4, 2) / (2 * 1.2 * 1.2));
        put(kBrowFrown, Vec3{-0.25 * std::tanh(p.x / 0.7), -0.3, 0.1} * (wb * inner));
        const Vec3 outward = normalize(Vec3{p.x, 0, p.z - 2.0});
        put(kPuff, outward * (0.7 * gauss(p - sideCheek, 1.9) * (1 - wv)) + Vec3{0, 0, 0.15} * wl);

        // Jaw: everything below the lip line and in front of the neck.
        const Vec3 q = p - chinBase;
        const double below = q.y * border.z - q.z * border.y;  // > 0 under the mandible border
        const double neck = 1.0 - smoothstep(-0.5, 3.5, below);
        const double front = smoothstep(h.jawHinge.z - 1.5, h.jawHinge.z + 2.5, p.z);
        // Near the corners the lower lip follows the jaw less, so the opening is an oval rather
        // than a box: the weight tapers like sqrt(1 - x^2) close to the lip line.
        // (p is the lip margin for cavity vertices, so a cavity column turns with its margin.)
        const double nearLine = 1.0 - smoothstep(0.0, 1.8, lipLineY(h, p.x) - p.y);
        const double taper = 1.0 - (1.0 - std::sqrt(std::max(0.0, 1.0 - rx * rx))) * nearLine * 0.75;
        jawWeight_[v] = (1.0 - up) * neck * front * taper;
    }
}

void FaceRig::buildClosure() {
    const HeadModel& h = head_;
    static const double kFalloff[] = {1.0, 0.72, 0.46, 0.25, 0.1, 0.03};
    for (std::uint32_t v = 0; v < h.rest.size(); ++v) {
        const VertexInfo& info = h.info[v];
        const int columnCount = int(h.upperLip.size());
        // Slit columns only (the corners close by themselves).
        const int mc = info.column + (columnCount - 1) / 2;
        if (mc <= 0 || mc >= columnCount - 1 || std::abs(info.column) >= (columnCount - 1) / 2) continue;
        if (info.part == VertexPart::Eyeball || info.eye != 0 || info.part == VertexPart::UpperLid ||
            info.part == VertexPart::LowerLid)
            continue;
        double share = 0;
        if (info.part == VertexPart::UpperLip) share = 0.45;
        else if (info.part == VertexPart::LowerLip) share = -0.55;
        else if (info.part == VertexPart::MouthCavity)
            share = info.rowsFromSlit > 0   ? 0.45 * (1 - 0.7 * info.cavityDepth)
                    : info.rowsFromSlit < 0 ? -0.55 * (1 - 0.7 * info.cavityDepth)
                                            : 0.0;
        else {
            const int r = info.rowsFromSlit;
            if (r == 0 || std::abs(r) > 5) continue;
            share = r > 0 ? 0.45 * kFalloff[r] : -0.55 * kFalloff[-r];
        }
        if (share != 0) closure_.push_back({v, std::uint32_t(mc), share});
    }
}

void FaceRig::buildLids() {
    const HeadModel& h = head_;
    std::map<int, int> lidColumn[2];  // grid column -> index into the lid lists
    for (int e = 0; e < 2; ++e) {
        const Vec3& c = h.eyeCenter[e];
        for (std::size_t j = 0; j < h.upperLid[e].size(); ++j) {
            lidColumn[e][h.info[h.upperLid[e][j]].column] = int(j);
            const double up = elevation(h.rest[h.upperLid[e][j]], c), down = elevation(h.rest[h.lowerLid[e][j]], c);
            const double meet = down + 0.25 * (up - down);
            upperLidTarget_[e].push_back(meet);
            lowerLidTarget_[e].push_back(meet);
        }
    }
    static const double kAbove[] = {1.0, 0.55, 0.3, 0.12, 0.04}, kBelow[] = {1.0, 0.5, 0.2, 0.05};
    for (std::uint32_t v = 0; v < h.rest.size(); ++v) {
        const VertexInfo& info = h.info[v];
        if (info.eye == 0) continue;
        const int e = info.eye > 0 ? 0 : 1;
        const auto it = lidColumn[e].find(info.column);
        if (it == lidColumn[e].end()) continue;
        const int j = it->second;
        const Vec3& c = h.eyeCenter[e];
        const double up = elevation(h.rest[h.upperLid[e][j]], c), down = elevation(h.rest[h.lowerLid[e][j]], c);
        const double meet = upperLidTarget_[e][j];
        LidPart part{v, e, 0.0, elevation(h.rest[v], c), j, false, Vec3{}};
        // Rotated onto the meeting line the two margins still differ a little in radius and x;
        // the correction brings them exactly together at full blink.
        const Vec3 upperClosed = rotateX(h.rest[h.upperLid[e][j]], c, up - meet);
        const Vec3 lowerClosed = rotateX(h.rest[h.lowerLid[e][j]], c, down - meet);
        const Vec3 together = (upperClosed + lowerClosed) * 0.5;
        if (info.part == VertexPart::Eyeball) {
            part.sheet = true;
        } else if (info.part == VertexPart::UpperLid) {
            part.angle = up - meet;
            part.correction = together - upperClosed;
        } else if (info.part == VertexPart::LowerLid) {
            part.angle = down - meet;
            part.correction = together - lowerClosed;
        } else {
            const int d = int(std::lround(info.row)) - h.eyeRow;
            if (d < 0 && -d < 5) part.angle = (up - meet) * kAbove[-d];
            else if (d > 0 && d < 4) part.angle = (down - meet) * kBelow[d];
            else continue;
        }
        lids_.push_back(part);
    }
}

std::vector<float> FaceRig::evaluate(const RigControls& controls) const {
    std::vector<float> out(head_.rest.size() * 3);
    evaluate(controls, out.data());
    return out;
}

void FaceRig::evaluate(const RigControls& controls, float* out) const {
    const RigControls& k = controls;
    const HeadModel& h = head_;
    std::vector<Vec3> p = h.rest;
    const double amounts[kLinearCount] = {k.lipRound, k.lipStretch, k.lipPress,  k.lowerLipTuck, k.upperLipRaise,
                                          k.smile,    k.browRaise,  k.browFrown, k.cheekPuff};
    for (int f = 0; f < kLinearCount; ++f) {
        if (amounts[f] == 0) continue;
        const Field& field = fields_[f];
        for (std::size_t i = 0; i < field.vertex.size(); ++i) {
            const std::uint32_t v = field.vertex[i];
            const double scale = field.sided ? amounts[f] * (1.0 + k.mouthAsymmetry * side_[v]) : amounts[f];
            p[v] += field.offset[i] * scale;
        }
    }
    // Jaw: rotation about the hinge, the angle scaled by the mask so the cheeks stretch smoothly.
    const double jawAngle = k.jawOpen * FaceRig::kMaxJawDegrees * kPi / 180.0;
    if (jawAngle != 0 || k.jawSideways != 0)
        for (std::size_t v = 0; v < p.size(); ++v) {
            const double w = jawWeight_[v];
            if (w <= 0) continue;
            // The condyles glide forward as the jaw opens, so the chin drops rather than swings back.
            p[v] = rotateX(p[v], h.jawHinge, jawAngle * w) + Vec3{0.35 * k.jawSideways, 0, 1.1 * k.jawOpen} * w;
        }
    // Lip contact: per slit column, close the gap by the press amount; and never let the lower
    // margin pass above the upper one.
    // The closure saturates (contact) from lipPress 0.7 on. Where the lower margin would rise
    // above the upper one, the remaining vertical overlap is removed as well; both terms vanish
    // as the gap does, so the motion stays continuous.
    const double press = clamp01(k.lipPress / 0.7);
    std::vector<Vec3> shift(h.upperLip.size());
    for (std::size_t c = 0; c < shift.size(); ++c) {
        const Vec3 gap = p[h.lowerLip[c]] - p[h.upperLip[c]];
        shift[c] = gap * press + Vec3{0, std::max(0.0, gap.y) * (1.0 - press), 0};
    }
    for (const ClosurePart& part : closure_) p[part.vertex] += shift[part.column] * part.share;
    // Blinks: lids rotate over the eyeball; the visible eyeball folds away under them.
    const double blink[2] = {clamp01(k.blinkLeft), clamp01(k.blinkRight)};
    for (const LidPart& part : lids_) {
        const double b = blink[part.eye];
        if (b <= 0) continue;
        const Vec3& c = h.eyeCenter[part.eye];
        double angle = part.angle * b;
        if (part.sheet) {
            const double upRest = elevation(h.rest[h.upperLid[part.eye][part.column]], c);
            const double downRest = elevation(h.rest[h.lowerLid[part.eye][part.column]], c);
            const double meet = upperLidTarget_[part.eye][part.column];
            const double top = upRest + (meet - upRest) * b, bottom = downRest + (meet - downRest) * b;
            angle = part.restAngle - softClamp(part.restAngle, bottom, top, 0.02);
        }
        p[part.vertex] = rotateX(p[part.vertex], c, angle) + part.correction * b;
    }
    for (std::size_t v = 0; v < p.size(); ++v) {
        out[3 * v] = float(p[v].x * 0.01);
        out[3 * v + 1] = float(p[v].y * 0.01);
        out[3 * v + 2] = float(p[v].z * 0.01);
    }
}

}  // namespace parley::synth
