#pragma once
// The part of the domain a function object reads at a step, in case coordinates: either
// everything (the default of FunctionObject::region()) or a union of axis-aligned boxes, whose
// bounds may be infinite (a water-level column has no top nor bottom).  The run (scourSphFoam's
// SphRun.C) unites the regions of the functions due at a step and fetches from the engine only
// the particles of the cells that overlap them (Backend::downloadCells): on the GPU a probe's
// neighbourhood instead of every particle (docs/validation.md, "Function objects on GPU runs:
// region downloads").  A function that reads a region must give the same result from any cloud
// that holds at least the particles inside it.

#include <array>
#include <vector>

namespace scour::functionObjects
{

struct RegionBox
{
    std::array<double, 3> min{0, 0, 0};
    std::array<double, 3> max{0, 0, 0};
};

class SampledRegion
{
public:
    // Nothing (the union of no boxes).
    SampledRegion() = default;
    static SampledRegion everything()
    {
        SampledRegion r;
        r.everything_ = true;
        return r;
    }

    bool isEverything() const { return everything_; }
    bool isEmpty() const { return !everything_ && boxes_.empty(); }
    // The boxes (empty when everything).
    const std::vector<RegionBox>& boxes() const { return boxes_; }

    void add(const RegionBox& box)
    {
        if (!everything_)
        {
            boxes_.push_back(box);
        }
    }
    void add(const SampledRegion& other)
    {
        if (other.everything_)
        {
            everything_ = true;
            boxes_.clear();
            return;
        }
        for (const RegionBox& b : other.boxes_)
        {
            add(b);
        }
    }

private:
    bool everything_ = false;
    std::vector<RegionBox> boxes_;
};

} // namespace scour::functionObjects
