#pragma once
// Particle type code, one 32-bit word per particle: the low byte is the kind (fluid, fixed
// boundary, boundary with prescribed motion), the next byte the index of its prescribed motion
// (Parameters::motion[]), the third byte the index of its phase (Parameters::phase[]; walls keep
// phase 0).

#include "core/HostDevice.H"

#include <cstdint>

namespace scour::sph
{

enum ParticleKind : std::uint32_t
{
    kindFluid = 0,
    kindFixedBoundary = 1,
    kindMovingBoundary = 2
};

SPH_HD std::uint32_t particleKind(std::uint32_t code)
{
    return code & 0xffu;
}
SPH_HD bool isFluid(std::uint32_t code)
{
    return particleKind(code) == kindFluid;
}
SPH_HD bool isBoundary(std::uint32_t code)
{
    return particleKind(code) != kindFluid;
}
SPH_HD std::uint32_t motionIndex(std::uint32_t code)
{
    return (code >> 8) & 0xffu;
}
SPH_HD std::uint32_t movingBoundaryCode(std::uint32_t motion)
{
    return kindMovingBoundary | (motion << 8);
}
SPH_HD std::uint32_t phaseIndex(std::uint32_t code)
{
    return (code >> 16) & 0xffu;
}
// The code of a fluid particle of phase `phase`.
SPH_HD std::uint32_t fluidCode(std::uint32_t phase)
{
    return kindFluid | (phase << 16);
}

} // namespace scour::sph
