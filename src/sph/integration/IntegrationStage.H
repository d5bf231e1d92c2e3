#pragma once
// Which update integrateParticle performs.

namespace scour::sph
{

enum class IntegrationStage : int
{
    SymplecticPredictor = 0, // x, u, rho to t + dt/2 from the forces at t (saves the state at t)
    SymplecticCorrector = 1, // to t + dt from the forces at t + dt/2 (plus shifting)
    Verlet = 2,              // leap over two steps: u^{n+1} = u^{n-1} + 2 dt a^n
    VerletEuler = 3          // the periodic Euler step of the Verlet scheme
};

} // namespace scour::sph
