#include "core/export/export_format.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace gac::exports {

namespace {

struct FormatInfo {
  ExportFormat format;
  std::string_view name;
  std::string_view extension;
};

constexpr std::array<FormatInfo, 8> kFormats = {{
    {ExportFormat::Csv, "csv", ".csv"},
    {ExportFormat::Gltf, "gltf", ".gltf"},
    {ExportFormat::Glb, "glb", ".glb"},
    {ExportFormat::Bvh, "bvh", ".bvh"},
    {ExportFormat::Mp4, "mp4", ".mp4"},
    {ExportFormat::Gif, "gif", ".gif"},
    {ExportFormat::Filmstrip, "filmstrip", ".png"},
    {ExportFormat::Plot, "plot", ".png"},
}};

}  // namespace

std::optional<ExportFormat> parseExportFormat(std::string_view name) {
  for (const FormatInfo& info : kFormats)
    if (info.name == name) return info.format;
  return std::nullopt;
}

std::string_view exportFormatName(ExportFormat format) {
  for (const FormatInfo& info : kFormats)
    if (info.format == format) return info.name;
  return "?";
}

std::string exportFormatList() {
  std::string list;
  for (const FormatInfo& info : kFormats) list += (list.empty() ? "" : ", ") + std::string(info.name);
  return list;
}

std::optional<ExportFormat> exportFormatFromExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png") return std::nullopt;
  for (const FormatInfo& info : kFormats)
    if (info.extension == extension) return info.format;
  return std::nullopt;
}

std::string_view exportFormatExtension(ExportFormat format) {
  for (const FormatInfo& info : kFormats)
    if (info.format == format) return info.extension;
  return "";
}

bool isRenderedFormat(ExportFormat format) {
  return format == ExportFormat::Mp4 || format == ExportFormat::Gif || format == ExportFormat::Filmstrip;
}

}  // namespace gac::exports
