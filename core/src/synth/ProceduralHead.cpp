#include "parley/synth/ProceduralHead.h"

#include <algorithm>
#include <cmath>

#include "HeadShape.h"

namespace parley::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Grid layout. Rows run from the crown (0) to the neck (kRows); knots pin the eye and mouth rows
// to the identity's features so openings always lie on grid rows.
constexpr int kRows = 57;
constexpr int kBrowRow = 13, kEyeRow = 21, kMouthRow = 39, kChinRow = 51;
constexpr int kHalfColumns = 44, kColumns = 2 * kHalfColumns;
constexpr int kEyeInnerCol = 8, kMouthCornerCol = 11, kEyeOuterCol = 23, kSideCol = 35;
constexpr int kEyeSheet = 6;      // eyeball rows between the lid margins
constexpr int kCavityPoints = 9;  // oral cavity points between the lip margins
constexpr double kLidThickness = 0.16;

double piecewise(double x, const std::vector<std::pair<double, double>>& knots) {
    for (std::size_t i = 1; i < knots.size(); ++i)
        if (x <= knots[i].first) {
            const double t = (x - knots[i - 1].first) / (knots[i].first - knots[i - 1].first);
            return knots[i - 1].second + t * (knots[i].second - knots[i - 1].second);
        }
    return knots.back().second;
}

Vec3 direction(double theta, double phi) {
    return {std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta)};
}
double polarOf(const Vec3& v) { return std::atan2(std::sqrt(v.x * v.x + v.z * v.z), v.y); }
double azimuthOf(const Vec3& v) { return std::atan2(v.x, v.z); }

struct ChainVertex {
    std::uint32_t id;
    double param;
};

// Triangulates the band between two neighbouring columns. Chains run from crown to neck; the
// step that keeps the new edge shortest in parameter space is taken, which gives quads where
// the chains match and fans where an opening meets a corner column.
void stitch(const std::vector<ChainVertex>& a, const std::vector<ChainVertex>& b, Mesh& mesh) {
    std::size_t i = 0, j = 0;
    while (i + 1 < a.size() || j + 1 < b.size()) {
        bool advanceA;
        if (i + 1 >= a.size()) advanceA = false;
        else if (j + 1 >= b.size()) advanceA = true;
        else advanceA = std::abs(a[i + 1].param - b[j].param) <= std::abs(b[j + 1].param - a[i].param);
        if (advanceA) {
            mesh.addFace({a[i].id, a[i + 1].id, b[j].id});
            ++i;
        } else {
            mesh.addFace({a[i].id, b[j + 1].id, b[j].id});
            ++j;
        }
    }
}

class HeadBuilder {
public:
    explicit HeadBuilder(const HeadIdentity& id) : shape_(id), f_(shape_.features()) {}

    HeadModel build();

private:
    HeadShape shape_;
    const HeadFeatures& f_;
    HeadModel head_;
    std::vector<std::pair<double, double>> rowKnots_, colKnots_;
    double eyePolar_ = 0, mouthPolar_ = 0, eyeInnerAz_ = 0, eyeOuterAz_ = 0, mouthAz_ = 0;

    double thetaOf(int column) const {
        return column >= 0 ? piecewise(column, colKnots_) : -piecewise(-column, colKnots_);
    }
    int signedColumn(int j) const { return j <= kHalfColumns ? j : j - kColumns; }
    // Position of an eye column inside the opening: 0 at the inner corner, 1 at the outer.
    double eyeFraction(int column) const {
        const double a = std::abs(thetaOf(column));
        return (a - eyeInnerAz_) / (eyeOuterAz_ - eyeInnerAz_);
    }
    bool isEyeColumn(int c) const { return std::abs(c) > kEyeInnerCol && std::abs(c) < kEyeOuterCol; }
    bool isMouthColumn(int c) const { return std::abs(c) < kMouthCornerCol; }
    // Half-openings of the eye (polar angle above and below the lid line) along its width.
    double lidOpening(int column, bool upper) const;

    std::uint32_t add(const Vec3& p, VertexInfo info) {
        head_.rest.push_back(p);
        head_.info.push_back(info);
        return std::uint32_t(head_.rest.size() - 1);
    }
    std::vector<ChainVertex> buildColumn(int j);
    void computeUpperness();
};

double HeadBuilder::lidOpening(int column, bool upper) const {
    if (!isEyeColumn(column)) return 0.0;
    const double s = clamp01(eyeFraction(column));
    // Almond: the upper lid peaks a little medially, the lower lid laterally.
    const double shaped = upper ? std::pow(s, 0.85) : std::pow(s, 1.15);
    const double profile = std::sin(kPi * shaped);
    const double dist = length(f_.eyeCenter - f_.rayOrigin) + f_.eyeRadius;
    return profile * f_.eyeOpenHeight * (upper ? 0.64 : 0.36) / dist;
}

std::vector<ChainVertex> HeadBuilder::buildColumn(int j) {
    const int c = signedColumn(j);
    const double theta = thetaOf(c);
    const int eye = isEyeColumn(c) ? (c > 0 ? 1 : -1) : 0;
    const double upOpen = lidOpening(c, true), downOpen = lidOpening(c, false);
    static const double kFalloff[] = {0.0, 0.72, 0.48, 0.28, 0.13, 0.04};
    std::vector<ChainVertex> chain;

    auto rowPolar = [&](int r) {
        double phi = piecewise(r, rowKnots_);
        const int d = r - kEyeRow;
        if (d < 0 && -d <= 5) phi -= upOpen * kFalloff[-d];
        if (d > 0 && d <= 5) phi += downOpen * kFalloff[d];
        return phi;
    };
    auto skin = [&](int r) {
        VertexInfo info;
        info.column = c;
        info.row = r;
        info.eye = std::abs(r - kEyeRow) <= 6 ? eye : 0;
        if (isMouthColumn(c) || std::abs(c) == kMouthCornerCol) info.rowsFromSlit = kMouthRow - r;
        Vec3 p = shape_.cast(f_.rayOrigin, direction(theta, rowPolar(r)));
        // Lids have a rim: the rows next to the margins stand out a little from the eyeball.
        if (eye != 0 && std::abs(r - kEyeRow) == 1) {
            const double s = clamp01(eyeFraction(c));
            p += shape_.gradient(p) * (0.5 * kLidThickness * std::sqrt(std::sin(kPi * s)));
        }
        return add(p, info);
    };

    for (int r = 1; r < kRows; ++r) {
        if (r == kEyeRow && eye != 0) {
            const double phi0 = eyePolar_ - upOpen, phi1 = eyePolar_ + downOpen;
            const double rim = kLidThickness * std::sqrt(std::sin(kPi * clamp01(eyeFraction(c))));
            for (int k = 0; k <= kEyeSheet + 1; ++k) {
                const double t = double(k) / (kEyeSheet + 1);
                VertexInfo info;
                info.column = c;
                info.eye = eye;
                info.row = r - 0.45 + 0.9 * t;
                info.part = k == 0               ? VertexPart::UpperLid
                            : k == kEyeSheet + 1 ? VertexPart::LowerLid
                                                 : VertexPart::Eyeball;
                Vec3 p = shape_.cast(f_.rayOrigin, direction(theta, phi0 + (phi1 - phi0) * t));
                if (info.part != VertexPart::Eyeball) p += shape_.gradient(p) * rim;
                const std::uint32_t id = add(p, info);
                chain.push_back({id, info.row});
                const int e = c > 0 ? 0 : 1;
                if (k == 0) head_.upperLid[e].push_back(id);
                if (k == kEyeSheet + 1) head_.lowerLid[e].push_back(id);
            }
        } else if (r == kMouthRow && isMouthColumn(c)) {
            const Vec3 p = shape_.cast(f_.rayOrigin, direction(theta, mouthPolar_));
            const double ratio = theta / mouthAz_;
            const double profile = std::sqrt(std::max(0.0, 1.0 - ratio * ratio));
            // (depth, height) of the cavity section, cm: inner upper lip, palate, back, floor,
            // inner lower lip.
            static const double kSection[kCavityPoints][2] = {{0.3, 0.22}, {0.75, 0.38},  {1.4, 0.45},
                                                              {2.1, 0.32}, {2.5, 0.0},    {2.1, -0.34},
                                                              {1.4, -0.5}, {0.75, -0.42}, {0.3, -0.24}};
            const int mouthIndex = c + kMouthCornerCol;
            VertexInfo lip;
            lip.column = c;
            lip.mouthColumn = mouthIndex;
            lip.row = r - 0.45;
            lip.part = VertexPart::UpperLip;
            const std::uint32_t up = add(p, lip);
            chain.push_back({up, lip.row});
            for (int k = 0; k < kCavityPoints; ++k) {
                VertexInfo info;
                info.column = c;
                info.mouthColumn = mouthIndex;
                info.part = VertexPart::MouthCavity;
                info.row = r - 0.4 + 0.8 * (k + 0.5) / kCavityPoints;
                info.cavityDepth = kSection[k][0] / 2.5;
                info.rowsFromSlit = kSection[k][1] > 0 ? 1 : kSection[k][1] < 0 ? -1 : 0;
                const double sx = 0.2 + 0.8 * profile;
                const Vec3 q = p + Vec3{-p.x * 0.15 * info.cavityDepth, kSection[k][1] * sx, -kSection[k][0] * profile};
                chain.push_back({add(q, info), info.row});
            }
            lip.part = VertexPart::LowerLip;
            lip.row = r + 0.45;
            const std::uint32_t down = add(p, lip);
            chain.push_back({down, lip.row});
            head_.upperLip[mouthIndex] = up;
            head_.lowerLip[mouthIndex] = down;
        } else {
            const std::uint32_t id = skin(r);
            chain.push_back({id, double(r)});
            if (r == kMouthRow && std::abs(c) == kMouthCornerCol) {
                const int mouthIndex = c + kMouthCornerCol;
                head_.upperLip[mouthIndex] = head_.lowerLip[mouthIndex] = id;
                head_.info[id].mouthColumn = mouthIndex;
            }
        }
    }
    return chain;
}

void HeadBuilder::computeUpperness() {
    // Above/below the lip line: exact for slit columns (topology decides), smooth beyond the
    // corners, where the boundary between the upper face and the jaw climbs back to the hinge.
    const Vec3 corner = f_.mouthCorner;
    for (std::size_t v = 0; v < head_.rest.size(); ++v) {
        VertexInfo& info = head_.info[v];
        const Vec3& p = head_.rest[v];
        if (info.mouthColumn >= 0 && info.part != VertexPart::Skin) {
            info.upperness = info.part == VertexPart::UpperLip   ? 1.0
                             : info.part == VertexPart::LowerLip ? 0.0
                             : info.rowsFromSlit > 0             ? 1.0
                             : info.rowsFromSlit < 0             ? 0.0
                                                                 : 0.5;
            continue;
        }
        const double ax = std::abs(p.x);
        const double back = clamp01((corner.z - p.z) / (corner.z - f_.jawHinge.z));
        const double boundary = corner.y + (f_.jawHinge.y - corner.y) * smoothstep(0.0, 1.0, back);
        const double lateral = std::max(0.0, ax - corner.x) + std::max(0.0, corner.z - p.z) * 0.5;
        const double band = std::min(2.0, 0.12 + 0.55 * lateral);
        info.upperness = smoothstep(-band, band, p.y - boundary);
        if (info.mouthColumn >= 0) info.upperness = 0.5;  // the corners themselves
    }
}

HeadModel HeadBuilder::build() {
    const Vec3 o = f_.rayOrigin;
    const Vec3 innerCorner = f_.eyeInnerCorner - o, outerCorner = f_.eyeOuterCorner - o;
    eyePolar_ = 0.5 * (polarOf(innerCorner) + polarOf(outerCorner));
    eyeInnerAz_ = azimuthOf(innerCorner);
    eyeOuterAz_ = azimuthOf(outerCorner);
    mouthPolar_ = polarOf(f_.mouthCenter - o);
    mouthAz_ = azimuthOf(f_.mouthCorner - o);
    const double browPolar = polarOf(f_.browCenter + Vec3{0, 1.2, 0} - o);
    const double chinPolar = polarOf(f_.chin - o);
    rowKnots_ = {
        {0, 0.0},    {kBrowRow, browPolar}, {kEyeRow, eyePolar_}, {kMouthRow, mouthPolar_}, {kChinRow, chinPolar},
        {kRows, kPi}};
    colKnots_ = {{0, 0.0},
                 {kEyeInnerCol, eyeInnerAz_},
                 {kMouthCornerCol, mouthAz_},
                 {kEyeOuterCol, eyeOuterAz_},
                 {kSideCol, 90 * kDeg},
                 {kHalfColumns, kPi}};

    head_.upperLip.assign(2 * kMouthCornerCol + 1, 0);
    head_.lowerLip.assign(2 * kMouthCornerCol + 1, 0);
    head_.lipMidline = kMouthCornerCol;
    VertexInfo poleInfo;
    const std::uint32_t top = add(shape_.cast(o, {0, 1, 0}), poleInfo);
    poleInfo.row = kRows;
    std::vector<std::vector<ChainVertex>> chains(kColumns);
    // Columns in increasing azimuth (right side, midline, left side) so every band is stitched
    // the same way round.
    for (int j = 0; j < kColumns; ++j) chains[j] = buildColumn(j);
    const std::uint32_t bottom = add(shape_.cast(o, {0, -1, 0}), poleInfo);

    Mesh& mesh = head_.mesh;
    for (int j = 0; j < kColumns; ++j) {
        const auto& a = chains[j];
        const auto& b = chains[(j + 1) % kColumns];
        mesh.addFace({top, a.front().id, b.front().id});
        stitch(a, b, mesh);
        mesh.addFace({a.back().id, bottom, b.back().id});
    }
    // Lid lists run from the inner corner outwards on both sides.
    std::reverse(head_.upperLid[1].begin(), head_.upperLid[1].end());
    std::reverse(head_.lowerLid[1].begin(), head_.lowerLid[1].end());
    computeUpperness();

    mesh.positions.resize(head_.rest.size() * 3);
    for (std::size_t v = 0; v < head_.rest.size(); ++v) {
        mesh.positions[3 * v] = float(head_.rest[v].x * 0.01);
        mesh.positions[3 * v + 1] = float(head_.rest[v].y * 0.01);
        mesh.positions[3 * v + 2] = float(head_.rest[v].z * 0.01);
    }
    head_.eyeCenter = {f_.eyeCenter, Vec3{-f_.eyeCenter.x, f_.eyeCenter.y, f_.eyeCenter.z}};
    head_.eyeRadius = f_.eyeRadius;
    head_.jawHinge = f_.jawHinge;
    head_.mouthCenter = f_.mouthCenter;
    head_.mouthCorner = f_.mouthCorner;
    head_.browCenter = f_.browCenter;
    head_.cheek = f_.cheek;
    head_.chin = f_.chin;
    head_.identity = shape_.identity();
    head_.gridRows = kRows;
    head_.gridColumns = kColumns;
    head_.eyeRow = kEyeRow;
    head_.mouthRow = kMouthRow;
    return std::move(head_);
}

}  // namespace

HeadModel buildHead(const HeadIdentity& identity) { return HeadBuilder(identity).build(); }

bool hasHeadTopology(const Mesh& mesh) {
    static const Mesh reference = buildHead().mesh;
    return mesh.vertexCount() == reference.vertexCount() && mesh.faceStart == reference.faceStart &&
           mesh.faceVertices == reference.faceVertices;
}

}  // namespace parley::synth
