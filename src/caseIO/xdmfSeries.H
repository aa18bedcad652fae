// ParaView entry file of a case: an XDMF 2 temporal collection with one
// Polyvertex grid per time folder (timeDirectories.H), whose geometry is the
// "position" field and whose attributes are all fields, referenced in the
// HDF5 state files by relative path (e.g. 0.05/particles.h5:/fields/pressure),
// so the case directory can be moved or copied as a whole.
// Attribute types: 1 component Scalar, 3 Vector, 9 Tensor, any other count
// (6 included) Matrix; int8/int32/int64 fields keep their integer types
// (ParaView: vtkCharArray, vtkIntArray, vtkLongArray).
// A 6-component field holds a symmetric tensor in VTK's order xx yy zz xy yz
// xz and is written as a Matrix: ParaView 5.11's XDMF Reader drops a Tensor6
// attribute and every attribute after it (seen with the solid's stresses).
// ParaView 5.11: open it with the "XDMF Reader" (Python: XDMFReader, the
// legacy Xdmf2 reader), as tests/paraview/renderState.py does. It turns the
// Polyvertex topology into one vertex cell per particle, so the particles
// render. Xdmf3ReaderS/T read points and arrays but make no cells for a
// Polyvertex grid without connectivity, so nothing is drawn: do not use them.
#pragma once
#include <string>

namespace sph
{
// Scans the time folders of caseDir and writes <caseDir>/<fileName> atomically
// (temporary + rename). FatalError if there is no time, or a state file lacks
// a 3-component "position" field or cannot be read.
void writeXdmfSeries(const std::string& caseDir, const std::string& fileName);

// The entry file's name: "<name of the case folder>.xdmf" ("damBreak3D.xdmf"
// for -case tutorials/damBreak3D, for "." inside it, and for "dir/").
std::string xdmfFileName(const std::string& caseDir);
}
