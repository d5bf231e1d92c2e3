#pragma once
// The CPU backend: std::vector storage and OpenMP "parallel for" loops over the particles calling
// the SPH_HD functions; a stable counting sort by cell key.

#include "backends/Backend.H"
#include "core/ParticleView.H"

#include <cstdint>
#include <vector>

namespace scour::sph
{

template <class Real> class CpuBackend final : public Backend<Real>
{
public:
    std::string name() const override { return "cpu"; }
    void setParameters(const Parameters<Real>& params, const CellGridView<Real>& grid) override;
    void uploadParticles(const ParticleSet& particles) override;
    void downloadParticles(ParticleSet& particles) const override;
    unsigned particleCount() const override { return n_; }
    void sortParticles() override;
    void computeBoundaryDensity() override;
    void computeInteraction() override;
    void updateSpsStress() override;
    void updateSedimentState() override;
    StepReductions<Real> reduce() const override;
    void integrate(IntegrationStage stage, Real dt, double time) override;
    std::vector<ExcludedParticle> collectExcluded() const override;
    void downloadDerivatives(std::vector<Real4<Real>>& accDrho,
                             std::vector<Real4<Real>>& shiftDivr) const override;

private:
    // One copy of the persistent arrays (two of them: the sort permutes from one to the other).
    struct State
    {
        std::vector<Vec3<double>> pos, pos0;
        std::vector<Real4<Real>> relPosMass, velRho, velRho0;
        std::vector<std::uint32_t> type, id;
        std::vector<Vec3<Real>> ghostOffset;
        std::vector<SymTensor<Real>> stress;
        std::vector<Real> porePressure;
        std::vector<int> exclusion;
        void resize(std::size_t n);
    };

    ParticleView<Real> view(State& s);
    ParticleView<Real> view() { return view(state_); }
    ParticleView<Real> view() const { return const_cast<CpuBackend*>(this)->view(); }
    CellGridView<Real> grid() const;

    Parameters<Real> params_{};
    CellGridView<Real> grid_{};
    unsigned n_ = 0;
    State state_, other_;
    std::vector<std::uint32_t> cellKey_, sortedKey_, order_, cellCount_;
    std::vector<std::uint32_t> cellBegin_, cellEnd_;
    std::vector<Real4<Real>> accDrho_, shiftDivr_;
    std::vector<SymTensor<Real>> strain_;
    std::vector<Real> viscDt_;
    std::vector<Real4<Real>> sediment_;
    std::vector<std::uint8_t> yielded_;
};

} // namespace scour::sph
