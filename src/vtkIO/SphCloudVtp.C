#include "SphCloudVtp.H"

namespace scour::vtkIO
{

PointCloud sphCloudPoints(const sphCase::SphCloudData& c, double time)
{
    PointCloud pc;
    pc.points = c.position;
    pc.time = time;
    pc.addVector("U", c.velocity);
    pc.addScalar("rho", c.density);
    if (!c.pressure.empty())
    {
        pc.addScalar("p", c.pressure);
    }
    pc.addScalar("mass", c.mass);
    pc.addLabel("phase", c.phase);
    pc.addLabel("origId", c.origId);
    pc.addLabel("type", c.type);
    pc.addVector("ghostOffset", c.ghostOffset);
    if (!c.yielded.empty())
    {
        pc.addLabel("yielded", c.yielded);
    }
    const auto scalars = [&](const char* name, const std::vector<double>& v)
    {
        if (!v.empty())
        {
            pc.addScalar(name, v);
        }
    };
    scalars("pSkeleton", c.skeletonPressure);
    scalars("pPore", c.porePressure);
    scalars("muApparent", c.apparentViscosity);
    scalars("cv", c.volumeFraction);
    scalars("strainRate", c.strainRate);
    return pc;
}

} // namespace scour::vtkIO
