#include "core/io/xml_support.hpp"

#include <charconv>
#include <limits>
#include <string_view>

#include "core/util/number_format.hpp"

namespace gac::io {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

SourceRef XmlFile::at(const XMLElement& element) const {
  return SourceRef{file_name_, element.GetLineNum(), element.Name()};
}

SourceRef XmlFile::at(const XMLElement& element, const XMLAttribute& attribute) const {
  return SourceRef{file_name_, attribute.GetLineNum(), element.Name()};
}

ElementReader::ElementReader(XmlFile& file, const XMLElement& element) : file_(file), element_(element) {}

ElementReader::~ElementReader() {
  const std::string parent = element_.Name();
  for (const XMLAttribute* attribute = element_.FirstAttribute(); attribute; attribute = attribute->Next())
    if (!used_attributes_.count(attribute->Name()))
      file_.warning(file_.at(element_, *attribute),
                    "unknown attribute \"" + std::string(attribute->Name()) + "\" of <" + parent + "> (ignored)");
  std::set<std::string> known_names;
  for (const XMLElement* child : used_children_) known_names.insert(child->Name());
  for (const XMLElement* child = element_.FirstChildElement(); child; child = child->NextSiblingElement()) {
    if (used_children_.count(child)) continue;
    const std::string name = child->Name();
    if (known_names.count(name))
      file_.warning(file_.at(*child), "a second <" + name + "> in <" + parent + "> is ignored");
    else
      file_.warning(file_.at(*child), "unknown element <" + name + "> in <" + parent + "> (ignored)");
  }
}

SourceRef ElementReader::at(const char* name) const {
  if (const XMLAttribute* found = element_.FindAttribute(name)) return file_.at(element_, *found);
  return at();
}

const XMLElement* ElementReader::child(const char* name, Need need) {
  const XMLElement* found = element_.FirstChildElement(name);
  if (found) used_children_.insert(found);
  else if (need == Need::Required)
    file_.error(at(), "missing required element <" + std::string(name) + "> in <" + element_.Name() + ">");
  return found;
}

std::vector<const XMLElement*> ElementReader::children(const char* name) {
  std::vector<const XMLElement*> found;
  for (const XMLElement* child = element_.FirstChildElement(name); child; child = child->NextSiblingElement(name)) {
    used_children_.insert(child);
    found.push_back(child);
  }
  return found;
}

void ElementReader::checkCount(const char* name, std::size_t actual, const char* child_name) {
  const XMLAttribute* count_attribute = attribute(name, Need::Required);
  if (!count_attribute) return;
  const auto count = parseInteger(count_attribute->Value());
  const SourceRef where = file_.at(element_, *count_attribute);
  if (!count || *count < 0) {
    file_.error(where, std::string(name) + " must be a non-negative integer, got \"" + count_attribute->Value() + "\"");
  } else if (static_cast<unsigned long long>(*count) != actual) {
    file_.error(where, std::string(name) + " is " + std::to_string(*count) + " but <" + element_.Name() + "> holds " +
                           std::to_string(actual) + " <" + child_name + "> element" + (actual == 1 ? "" : "s"));
  }
}

const XMLAttribute* ElementReader::attribute(const char* name, Need need) {
  used_attributes_.insert(name);
  const XMLAttribute* found = element_.FindAttribute(name);
  if (!found && need == Need::Required)
    file_.error(at(), "missing required attribute \"" + std::string(name) + "\" of <" + element_.Name() + ">");
  return found;
}

bool ElementReader::number(const char* name, double& out, Need need) {
  const XMLAttribute* found = attribute(name, need);
  if (!found) return false;
  const auto value = parseNumber(found->Value());
  if (!value) {
    file_.error(file_.at(element_, *found),
                std::string(name) + " must be a number, got \"" + found->Value() + "\"");
    return false;
  }
  out = *value;
  return true;
}

bool ElementReader::number(const char* name, float& out, Need need) {
  double wide = out;
  if (!number(name, wide, need)) return false;
  out = static_cast<float>(wide);
  return true;
}

bool ElementReader::integer(const char* name, int& out, Need need) {
  const XMLAttribute* found = attribute(name, need);
  if (!found) return false;
  const auto value = parseInteger(found->Value());
  if (!value || *value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max()) {
    file_.error(file_.at(element_, *found),
                std::string(name) + " must be an integer, got \"" + found->Value() + "\"");
    return false;
  }
  out = static_cast<int>(*value);
  return true;
}

bool ElementReader::unsignedInteger(const char* name, std::uint64_t& out, Need need) {
  const XMLAttribute* found = attribute(name, need);
  if (!found) return false;
  std::string_view digits = found->Value();
  while (!digits.empty() && digits.front() == ' ') digits.remove_prefix(1);
  while (!digits.empty() && digits.back() == ' ') digits.remove_suffix(1);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || digits.front() == '-' || error != std::errc() || end != digits.data() + digits.size()) {
    file_.error(file_.at(element_, *found),
                std::string(name) + " must be a non-negative integer, got \"" + found->Value() + "\"");
    return false;
  }
  out = value;
  return true;
}

bool ElementReader::boolean(const char* name, bool& out, Need need) {
  const XMLAttribute* found = attribute(name, need);
  if (!found) return false;
  const std::string value = found->Value();
  if (value == "true") out = true;
  else if (value == "false") out = false;
  else {
    file_.error(file_.at(element_, *found), std::string(name) + " must be \"true\" or \"false\", got \"" + value + "\"");
    return false;
  }
  return true;
}

bool ElementReader::text(const char* name, std::string& out, Need need) {
  const XMLAttribute* found = attribute(name, need);
  if (!found) return false;
  out = found->Value();
  return true;
}

std::vector<double> readStepList(ElementReader& section, const std::string& path) {
  std::vector<double> values;
  readCounted(section, "number", "Step", [&](ElementReader& step, std::size_t i) {
    double value = 0.0;
    step.number("value", value);
    values.push_back(value);
    step.file().record(indexed(path, i), step.at("value"));
  });
  return values;
}

bool ElementReader::vec3(Vec3& out, Need need, const std::string& prefix) {
  Vec3 value = out;
  const bool x = number((prefix + "x").c_str(), value.x, need);
  const bool y = number((prefix + "y").c_str(), value.y, need);
  const bool z = number((prefix + "z").c_str(), value.z, need);
  out = value;
  return x && y && z;
}

bool ElementReader::flags(const std::string& prefix, const std::string& suffix, AxisFlags& out, Need need) {
  const bool x = boolean((prefix + "x" + suffix).c_str(), out.x, need);
  const bool y = boolean((prefix + "y" + suffix).c_str(), out.y, need);
  const bool z = boolean((prefix + "z" + suffix).c_str(), out.z, need);
  return x && y && z;
}

namespace {

std::string withPointZero(std::string text) {
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // 'n' covers nan and inf
  return text;
}

}  // namespace

std::string xmlNumber(double value) { return withPointZero(formatNumber(value)); }
std::string xmlNumber(float value) { return withPointZero(formatNumber(value)); }

XMLElement* addElement(tinyxml2::XMLNode& parent, const char* name) {
  return parent.InsertEndChild(parent.GetDocument()->NewElement(name))->ToElement();
}

void addNamed(XMLElement& parent, const char* name, const char* attribute, const std::string& value) {
  addElement(parent, name)->SetAttribute(attribute, value.c_str());
}

void writeStepList(XMLElement& parent, const char* name, const std::vector<double>& values) {
  XMLElement* section = addElement(parent, name);
  section->SetAttribute("number", static_cast<std::uint64_t>(values.size()));
  for (double value : values) addNamed(*section, "Step", "value", xmlNumber(value));
}

void setVec3(XMLElement& element, const Vec3& value, const std::string& prefix) {
  element.SetAttribute((prefix + "x").c_str(), xmlNumber(value.x).c_str());
  element.SetAttribute((prefix + "y").c_str(), xmlNumber(value.y).c_str());
  element.SetAttribute((prefix + "z").c_str(), xmlNumber(value.z).c_str());
}

void setFlags(XMLElement& element, const std::string& prefix, const std::string& suffix, const AxisFlags& flags) {
  element.SetAttribute((prefix + "x" + suffix).c_str(), xmlBool(flags.x));
  element.SetAttribute((prefix + "y" + suffix).c_str(), xmlBool(flags.y));
  element.SetAttribute((prefix + "z" + suffix).c_str(), xmlBool(flags.z));
}

std::string printDocument(const tinyxml2::XMLDocument& document) {
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

const XMLElement* parseXml(tinyxml2::XMLDocument& document, const std::string& text, XmlFile& file,
                           const char* root_name) {
  const std::string expected = "<" + std::string(root_name) + ">";
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    file.error({file.fileName(), 1, ""}, "the file is empty; expected " + expected);
    return nullptr;
  }
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    std::string detail = document.ErrorStr();
    // tinyxml2 says "Error=NAME ErrorID=N (0xN) Line number=L: detail"; keep the detail.
    if (auto colon = detail.find(": "); colon != std::string::npos) detail = detail.substr(colon + 2);
    file.error({file.fileName(), document.ErrorLineNum(), ""},
               std::string("malformed XML: ") + document.ErrorName() + (detail.empty() ? "" : " (" + detail + ")"));
    return nullptr;
  }
  const XMLElement* root = document.RootElement();
  if (!root) {
    file.error({file.fileName(), 1, ""}, "no root element; expected " + expected);
    return nullptr;
  }
  if (std::string(root->Name()) != root_name) {
    file.error(file.at(*root), "unknown root element <" + std::string(root->Name()) + "> (expected " + expected + ")");
    return nullptr;
  }
  for (const XMLElement* extra = root->NextSiblingElement(); extra; extra = extra->NextSiblingElement())
    file.warning(file.at(*extra), "a second root element <" + std::string(extra->Name()) + "> is ignored");
  return root;
}

}  // namespace gac::io
