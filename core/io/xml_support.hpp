#pragma once
// Reading and writing the thesis' XML files with tinyxml2: attribute parsing that reports
// file, line and element, required and unknown children, and number formatting.

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "core/model/validation.hpp"
#include "core/model/vec3.hpp"
#include "core/util/diagnostics.hpp"

namespace gac::io {

/// One XML file being read: its name, the diagnostics and the source index being filled.
class XmlFile {
 public:
  XmlFile(std::string file_name, Diagnostics& diagnostics, SourceIndex& sources)
      : file_name_(std::move(file_name)), diagnostics_(diagnostics), sources_(sources) {}

  const std::string& fileName() const { return file_name_; }
  SourceRef at(const tinyxml2::XMLElement& element) const;
  SourceRef at(const tinyxml2::XMLElement& element, const tinyxml2::XMLAttribute& attribute) const;
  void error(const SourceRef& where, std::string message) { diagnostics_.error(where, std::move(message)); }
  void warning(const SourceRef& where, std::string message) { diagnostics_.warning(where, std::move(message)); }
  /// Notes that the model value at `path` came from `where`.
  void record(const std::string& path, const SourceRef& where) { sources_[path] = where; }

 private:
  std::string file_name_;
  Diagnostics& diagnostics_;
  SourceIndex& sources_;
};

enum class Need { Required, Optional };

/// Reads one element's attributes and children. Whatever nobody asked for is reported as
/// unknown (a warning) when the reader goes out of scope.
class ElementReader {
 public:
  ElementReader(XmlFile& file, const tinyxml2::XMLElement& element);
  ElementReader(const ElementReader&) = delete;
  ElementReader& operator=(const ElementReader&) = delete;
  ~ElementReader();

  XmlFile& file() { return file_; }
  const tinyxml2::XMLElement& element() const { return element_; }
  SourceRef at() const { return file_.at(element_); }
  /// Where attribute `name` sits (its own line), or the element if absent.
  SourceRef at(const char* name) const;

  /// The first child called `name`, or nullptr; a required one missing is an error.
  const tinyxml2::XMLElement* child(const char* name, Need need = Need::Optional);
  /// Every child called `name`, in order.
  std::vector<const tinyxml2::XMLElement*> children(const char* name);
  /// Checks the count attribute `name` against `actual` children called `child_name`.
  void checkCount(const char* name, std::size_t actual, const char* child_name);

  bool has(const char* name) const { return element_.FindAttribute(name) != nullptr; }
  bool number(const char* name, double& out, Need need = Need::Required);
  bool number(const char* name, float& out, Need need = Need::Required);
  bool integer(const char* name, int& out, Need need = Need::Required);
  bool unsignedInteger(const char* name, std::uint64_t& out, Need need = Need::Required);
  bool boolean(const char* name, bool& out, Need need = Need::Required);
  bool text(const char* name, std::string& out, Need need = Need::Required);
  /// Attributes x, y, z (or prefix + x/y/z).
  bool vec3(Vec3& out, Need need = Need::Required, const std::string& prefix = "");
  /// Attributes use_x, use_y, use_z style: prefix + "x" + suffix, ...
  bool flags(const std::string& prefix, const std::string& suffix, AxisFlags& out, Need need = Need::Required);

 private:
  const tinyxml2::XMLAttribute* attribute(const char* name, Need need);

  XmlFile& file_;
  const tinyxml2::XMLElement& element_;
  std::set<std::string> used_attributes_;
  std::set<const tinyxml2::XMLElement*> used_children_;
};

/// Reads child `name` of `parent` with read(its reader), noting the child's place at `path` (a
/// JSON pointer) first; false if there is none (an error if `need` is Required).
template <typename Read>
bool readChild(ElementReader& parent, const char* name, Need need, const std::string& path, Read read) {
  const tinyxml2::XMLElement* child = parent.child(name, need);
  if (!child) return false;
  ElementReader reader(parent.file(), *child);
  parent.file().record(path, reader.at());
  read(reader);
  return true;
}
/// The same for an optional child.
template <typename Read>
bool readChild(ElementReader& parent, const char* name, const std::string& path, Read read) {
  return readChild(parent, name, Need::Optional, path, read);
}

/// Reads the optional attribute `name` as one of an enum's names (`names`, parsed by `parse`);
/// another name is an error saying which `what` it is not.
template <typename Enum>
void readEnum(ElementReader& r, const char* name, Enum& out, std::optional<Enum> (*parse)(std::string_view),
              std::string_view names, const std::string& what) {
  std::string text;
  if (!r.text(name, text, Need::Optional)) return;
  if (auto parsed = parse(text)) out = *parsed;
  else r.file().error(r.at(name), unknownName(what, text, names));
}

/// Reads a counted list <SECTION COUNT="n"><ITEM/>...</SECTION> (its count checked against
/// the items), calling read_item(item reader, index).
template <typename ReadItem>
void readCounted(ElementReader& section, const char* count, const char* item, ReadItem read_item) {
  const auto items = section.children(item);
  section.checkCount(count, items.size(), item);
  for (std::size_t i = 0; i < items.size(); ++i) {
    ElementReader reader(section.file(), *items[i]);
    read_item(reader, i);
  }
}

/// The JSON pointer of item `index` of the list at `path`.
inline std::string indexed(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

/// The numbers of a counted list <SECTION number="n"><Step value="..."/>...</SECTION> (time
/// steps, physics steps), each value's place noted at `path`/i.
std::vector<double> readStepList(ElementReader& section, const std::string& path);

/// The text of a number for an XML attribute: shortest round-trip form, with ".0" added to
/// whole numbers as the thesis writes them ("5.0", "-1.4", "1e-07").
std::string xmlNumber(double value);
std::string xmlNumber(float value);
inline const char* xmlBool(bool value) { return value ? "true" : "false"; }

/// Appends a new child element called `name` to `parent`.
tinyxml2::XMLElement* addElement(tinyxml2::XMLNode& parent, const char* name);
/// Appends a child element called `name` with one attribute: <name attribute="value"/>.
void addNamed(tinyxml2::XMLElement& parent, const char* name, const char* attribute, const std::string& value);
/// Appends `values` as the counted list readStepList reads, as child `name` of `parent`.
void writeStepList(tinyxml2::XMLElement& parent, const char* name, const std::vector<double>& values);
/// Sets attributes x, y, z (or prefix + x/y/z).
void setVec3(tinyxml2::XMLElement& element, const Vec3& value, const std::string& prefix = "");
/// Sets prefix + "x" + suffix, ... to "true"/"false".
void setFlags(tinyxml2::XMLElement& element, const std::string& prefix, const std::string& suffix, const AxisFlags& flags);
/// The whole document as text, with the XML declaration and four-space indentation.
std::string printDocument(const tinyxml2::XMLDocument& document);

/// Parses `text` into `document`; reports an empty file, malformed XML or a root element
/// other than `root_name`. Returns the root element when all is well.
const tinyxml2::XMLElement* parseXml(tinyxml2::XMLDocument& document, const std::string& text, XmlFile& file,
                                     const char* root_name);

}  // namespace gac::io
