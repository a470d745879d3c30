#include "core/export/animation_files.hpp"

#include "core/export/bvh_export.hpp"
#include "core/export/csv_export.hpp"
#include "core/export/gltf_export.hpp"

namespace gac::exports {

bool isAnimationFileFormat(ExportFormat format) {
  return format == ExportFormat::Csv || format == ExportFormat::Gltf || format == ExportFormat::Glb ||
         format == ExportFormat::Bvh;
}

Diagnostics writeAnimationFile(ExportFormat format, const std::filesystem::path& path, const Project& project,
                               const sim::Model& model, const sim::Trajectory& trajectory,
                               const AnimationFileOptions& options) {
  switch (format) {
    case ExportFormat::Csv: return writeAnimationCsv(path, model, trajectory, options.unit_scale);
    case ExportFormat::Gltf:
    case ExportFormat::Glb: {
      GltfOptions gltf;
      gltf.binary = format == ExportFormat::Glb;
      gltf.ground = options.ground;
      gltf.unit_scale = options.unit_scale;
      gltf.name = project.name.empty() ? std::string("animation") : project.name;
      return writeGltf(path, project.structure, model, trajectory, gltf);
    }
    case ExportFormat::Bvh: return writeBvh(path, project.structure, model, trajectory, {options.unit_scale});
    default: break;
  }
  Diagnostics diagnostics;
  diagnostics.error({path.string(), 0, ""},
                    std::string(exportFormatName(format)) + " is not an animation file format of core");
  return diagnostics;
}

}  // namespace gac::exports
