#pragma once
// The formats `gac export` and the editor's Export animation... write.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace gac::exports {

enum class ExportFormat { Csv, Gltf, Glb, Bvh, Mp4, Gif, Filmstrip, Plot };

/// The format named `name` (as on the command line: "csv", "gltf", ...), if any.
std::optional<ExportFormat> parseExportFormat(std::string_view name);
/// The command-line name of `format`.
std::string_view exportFormatName(ExportFormat format);
/// Every name, comma separated, for messages and help.
std::string exportFormatList();
/// The format a file name's extension implies (.png is ambiguous: none).
std::optional<ExportFormat> exportFormatFromExtension(const std::filesystem::path& path);
/// The usual file extension, with its dot.
std::string_view exportFormatExtension(ExportFormat format);
/// Drawn with the editor's renderer (filmstrip, mp4, gif).
bool isRenderedFormat(ExportFormat format);

}  // namespace gac::exports
