#pragma once
// The head's shape as a signed distance field: smooth unions of ellipsoids and capsules for the
// cranium, face, jaw, neck, nose, cheeks, brows, lips and eyes, shaped by the identity. The
// surface mesh is made by casting rays from a centre inside the head (the head is star-shaped
// from there), so the same parameter grid gives every speaker the same topology.
// Units: centimetres, y up, z forward (the face looks along +z), x to the speaker's left.
#include "parley/synth/HeadIdentity.h"
#include "parley/synth/Vec3.h"

namespace parley::synth {

struct HeadFeatures {
    Vec3 rayOrigin;  // centre the surface is parameterised from
    Vec3 eyeCenter;  // left eyeball centre (+x); the right one mirrors it
    double eyeRadius = 0;
    Vec3 eyeInnerCorner, eyeOuterCorner;  // left eye, at the lid line
    double eyeOpenHeight = 0;             // palpebral opening at rest (cm)
    Vec3 mouthCenter;                     // front of the lip line at the midline
    Vec3 mouthCorner;                     // left corner
    Vec3 browCenter;                      // left brow middle
    Vec3 chin;                            // lowest front point of the chin
    Vec3 jawHinge;                        // a point on the jaw's rotation axis (the axis is x)
    Vec3 cheek;                           // left cheek (buccal) centre
    Vec3 noseTip;
};

class HeadShape {
public:
    explicit HeadShape(const HeadIdentity& identity);

    double distance(const Vec3& p) const;  // < 0 inside
    Vec3 gradient(const Vec3& p) const;    // outward normal direction
    // Outermost surface point along origin + t*dir (dir normalised), t in (0, maxT].
    Vec3 cast(const Vec3& origin, const Vec3& dir, double maxT = 40.0) const;
    const HeadFeatures& features() const { return f_; }
    const HeadIdentity& identity() const { return id_; }

private:
    HeadIdentity id_;
    HeadFeatures f_;
    double skull(const Vec3& p) const;
    double face(const Vec3& p) const;
};

}  // namespace parley::synth
