#pragma once
// Host helpers for Parameters: the derived constants, and the conversion between the double
// parameters an application builds and the Real the engine runs in.

#include "core/Parameters.H"

namespace scour::sph
{

// Computes h, the support, B, eta^2, the kernel normalisation, W(dp) and the free-surface
// threshold.  Throws std::invalid_argument for inconsistent values (dimension, dp, c0...).
template <class Real> void finaliseParameters(Parameters<Real>& p);

// Same parameters in another Real (every field converted).
template <class To, class From> Parameters<To> convertParameters(const Parameters<From>& p);

} // namespace scour::sph
