#pragma once
// particles.vtp: the particle set as a VTK PolyData file, every field in double precision so a
// restart continues bitwise. Point fields: U [m/s], p [Pa], kind, id, patch, parent, normal.
// Field data: time [s], spacing dx [m]; strings: patchNames, patchKinds.
#include <filesystem>

#include "io/vtk/VtkPolyData.hpp"
#include "particles/ParticleSet.hpp"

namespace mlpgr::particles {

struct ParticleFileHeader {
  double time = 0.0;
  double spacing = 0.0;  ///< initial particle spacing dx [m]
};

io::vtk::PolyData toPolyData(const ParticleSet& set, const ParticleFileHeader& header);
ParticleSet fromPolyData(const io::vtk::PolyData& data, ParticleFileHeader& header,
                         const std::string& source);

void writeParticleFile(const std::filesystem::path& file, const ParticleSet& set,
                       const ParticleFileHeader& header, io::vtk::Format format = io::vtk::Format::Binary);
/// Throws IoError naming the file when it is missing, unreadable or lacks a field.
ParticleSet readParticleFile(const std::filesystem::path& file, ParticleFileHeader& header);

}  // namespace mlpgr::particles
