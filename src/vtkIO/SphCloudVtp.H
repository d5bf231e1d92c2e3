#pragma once
// The SPH cloud of a time directory (sphCase/SphCloud.H) as a VTK point cloud: every particle with
// the point arrays U, rho, p, mass, phase, origId, type, ghostOffset and, in multiphase runs, the
// outputs yielded, pSkeleton, pPore, muApparent, cv and strainRate (the names of the lagrangian
// fields, so that our .vtp and foamToVTK's agree).

#include "PointCloudVtp.H"
#include "SphCloud.H"

namespace scour::vtkIO
{

PointCloud sphCloudPoints(const sphCase::SphCloudData& cloud, double time);

} // namespace scour::vtkIO
