#pragma once
// Particles escaped through the walls: the space the walls enclose, taken from the initial
// particles, against which the fluid particles of later steps are tested (host code, run by the
// application on the particles it downloads; docs/reliability.md).
//
// The bounding box of the wall particles is cut into voxels of one particle spacing dp.  A voxel
// is wall when a wall particle lies in it or in a voxel next to it (SPH fluid cannot pass a gap
// narrower than about two spacings, and a layer of particles dp apart then leaves no hole
// between voxels).  The fluid's space is flood-filled from the voxels of the initial fluid
// particles through the other voxels, face to face, never leaving the box.  A fluid particle
// has escaped when it lies
//   * in a voxel of the box outside the fluid's space and not wall (behind a wall, inside a
//     closed obstacle), or
//   * outside the box across a face the fluid's space does not reach (the sides and the bottom
//     of an open tank: the fill reaches its top face, so particles over the top are not
//     counted; a closed tank has no open face).
// Moving walls change the enclosure: the check is then off (active() false), as it is when the
// box would need more than 2^26 voxels or there is no wall particle.

#include "core/Parameters.H"
#include "core/ParticleSet.H"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace scour::sph
{

class WallEnclosure
{
public:
    // "p": finalised parameters; "particles": the initial state (engine coordinates).
    WallEnclosure(const ParticleSet& particles, const Parameters<double>& p);

    bool active() const { return active_; }
    // Why the check is off (empty when active).
    const std::string& inactiveReason() const { return reason_; }
    // Whether the fluid's space reaches face f of the box (0 -x, 1 +x, 2 -y, 3 +y, 4 -z, 5 +z).
    bool openFace(int f) const { return open_[std::size_t(f)]; }

    // The indices of the fluid particles of "particles" that escaped (empty when not active).
    std::vector<std::size_t> escaped(const ParticleSet& particles) const;

private:
    enum Voxel : std::uint8_t
    {
        empty = 0,
        wall = 1,
        fluid = 2
    };
    // The voxel index of x, or -1 outside the box; "outsideFace": the face it is beyond.
    std::int64_t voxelOf(const Vec3<double>& x, int& outsideFace) const;

    bool active_ = false;
    std::string reason_;
    int dimension_ = 2;
    double cell_ = 1;
    Vec3<double> lo_{0, 0, 0};
    std::array<std::int64_t, 3> n_{1, 1, 1};
    std::vector<std::uint8_t> voxels_;
    std::array<bool, 6> open_{};
};

} // namespace scour::sph
