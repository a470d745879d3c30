// Structure.xml (thesis appendix A.1): bodies, revolute joints and fixed joints.
// Extensions: <Colour r g b/> and <Static value/> in a Body, the inactive Dimension
// attribute (radius of a box, x/y/z of a sphere) when not default, <Name> of a fixed joint.

#include "core/io/thesis_xml.hpp"
#include "core/model/enum_names.hpp"

namespace gac::io {

namespace {

using tinyxml2::XMLElement;

/// Reads the `value` attribute of child `name` into `out`, noting where it came from.
template <typename Read>
void readValueChild(ElementReader& parent, const char* name, Need need, const std::string& path, Read read) {
  if (const XMLElement* child = parent.child(name, need)) {
    ElementReader reader(parent.file(), *child);
    read(reader);
    parent.file().record(path, reader.at());
  }
}

Body readBody(ElementReader& element, const std::string& path) {
  Body body;
  body.source = element.at();
  XmlFile& file = element.file();
  file.record(path, body.source);
  readValueChild(element, "Name", Need::Required, path + "/name", [&](ElementReader& r) { r.text("value", body.name); });
  readValueChild(element, "Material", Need::Optional, path + "/material",
                 [&](ElementReader& r) { r.text("name", body.material); });
  bool shape_known = false;  // without it, Dimension's attributes are not checked
  readValueChild(element, "Type", Need::Required, path + "/shape", [&](ElementReader& r) {
    std::string type;
    if (!r.text("value", type)) return;
    if (auto shape = parseBodyShape(type)) {
      body.shape = *shape;
      shape_known = true;
    } else file.error(r.at("value"), unknownName("body type", type, bodyShapeNames()));
  });
  readValueChild(element, "Position", Need::Required, path + "/position",
                 [&](ElementReader& r) { r.vec3(body.position); });
  readValueChild(element, "Orientation", Need::Optional, path + "/orientation", [&](ElementReader& r) {
    r.number("angle", body.orientation.angle_deg);
    r.vec3(body.orientation.axis);
  });
  readValueChild(element, "COM_local_position", Need::Optional, path + "/com_offset",
                 [&](ElementReader& r) { r.vec3(body.com_offset); });
  readValueChild(element, "Mass", Need::Required, path + "/mass", [&](ElementReader& r) { r.number("value", body.mass); });
  if (const XMLElement* dimension = element.child("Dimension", Need::Required)) {
    ElementReader r(file, *dimension);
    const bool box = body.shape == BodyShape::Box;
    r.vec3(body.half_extents, shape_known && box ? Need::Required : Need::Optional);
    r.number("radius", body.radius, shape_known && !box ? Need::Required : Need::Optional);
    file.record(path + "/half_extents", r.at());
    file.record(path + "/radius", r.at());
  }
  readValueChild(element, "Colour", Need::Optional, path + "/colour", [&](ElementReader& r) {
    r.number("r", body.colour.r);
    r.number("g", body.colour.g);
    r.number("b", body.colour.b);
  });
  readValueChild(element, "Static", Need::Optional, path + "/is_static",
                 [&](ElementReader& r) { r.boolean("value", body.is_static); });
  return body;
}

/// Reads <Actors actor0 actor1/> into the two body names.
void readActors(ElementReader& element, const std::string& path, std::string& body0, std::string& body1) {
  if (const XMLElement* actors = element.child("Actors", Need::Required)) {
    ElementReader r(element.file(), *actors);
    r.text("actor0", body0);
    r.text("actor1", body1);
    element.file().record(path + "/body0", r.at("actor0"));
    element.file().record(path + "/body1", r.at("actor1"));
  }
}

HingeJoint readHinge(ElementReader& element, const std::string& path) {
  HingeJoint hinge;
  hinge.source = element.at();
  element.file().record(path, hinge.source);
  readValueChild(element, "Name", Need::Required, path + "/name", [&](ElementReader& r) { r.text("value", hinge.name); });
  readActors(element, path, hinge.body0, hinge.body1);
  readValueChild(element, "Anchor", Need::Required, path + "/anchor", [&](ElementReader& r) { r.vec3(hinge.anchor); });
  readValueChild(element, "Axis", Need::Required, path + "/axis", [&](ElementReader& r) { r.vec3(hinge.axis); });
  if (const XMLElement* limits = element.child("Limits")) {
    ElementReader r(element.file(), *limits);
    r.number("low", hinge.limit_low_deg);
    r.number("high", hinge.limit_high_deg);
    element.file().record(path + "/limit_low_deg", r.at("low"));
    element.file().record(path + "/limit_high_deg", r.at("high"));
  }
  readValueChild(element, "Max_force", Need::Optional, path + "/max_force",
                 [&](ElementReader& r) { r.number("value", hinge.max_force); });
  return hinge;
}

FixedJoint readFixedJoint(ElementReader& element, const std::string& path) {
  FixedJoint joint;
  joint.source = element.at();
  element.file().record(path, joint.source);
  readValueChild(element, "Name", Need::Optional, path + "/name", [&](ElementReader& r) { r.text("value", joint.name); });
  readActors(element, path, joint.body0, joint.body1);
  return joint;
}

/// Reads a counted section: <SECTION COUNT="n"><ITEM/>...</SECTION>.
template <typename ReadItem>
void readSection(ElementReader& root, const char* section, Need need, const char* count, const char* item,
                 const char* path, ReadItem read_item) {
  const XMLElement* element = root.child(section, need);
  if (!element) return;
  ElementReader reader(root.file(), *element);
  root.file().record(path, reader.at());
  readCounted(reader, count, item,
              [&](ElementReader& item_reader, std::size_t i) { read_item(item_reader, indexed(path, i)); });
}

void addValue(XMLElement& parent, const char* name, const char* attribute, const std::string& value) {
  addElement(parent, name)->SetAttribute(attribute, value.c_str());
}

}  // namespace

void readStructureXml(ElementReader& root, Structure& structure) {
  root.file().record("/structure", root.at());
  readSection(root, "Bodies", Need::Required, "number_of_bodies", "Body", "/structure/bodies",
              [&](ElementReader& r, const std::string& path) { structure.bodies.push_back(readBody(r, path)); });
  readSection(root, "Revolute_Joints", Need::Optional, "number_of_revolute_joints", "Joint", "/structure/hinges",
              [&](ElementReader& r, const std::string& path) { structure.hinges.push_back(readHinge(r, path)); });
  readSection(root, "Fixed_Joints", Need::Optional, "number_of_fixed_joints", "Joint", "/structure/fixed_joints",
              [&](ElementReader& r, const std::string& path) { structure.fixed_joints.push_back(readFixedJoint(r, path)); });
}

void writeStructureXml(const Structure& structure, tinyxml2::XMLDocument& document) {
  XMLElement* root = addElement(document, "Structure");
  XMLElement* bodies = addElement(*root, "Bodies");
  bodies->SetAttribute("number_of_bodies", static_cast<std::uint64_t>(structure.bodies.size()));
  const Body defaults;
  for (const Body& body : structure.bodies) {
    XMLElement* element = addElement(*bodies, "Body");
    addValue(*element, "Name", "value", body.name);
    addValue(*element, "Material", "name", body.material);
    addValue(*element, "Type", "value", std::string(toString(body.shape)));
    setVec3(*addElement(*element, "Position"), body.position);
    XMLElement* orientation = addElement(*element, "Orientation");
    orientation->SetAttribute("angle", xmlNumber(body.orientation.angle_deg).c_str());
    setVec3(*orientation, body.orientation.axis);
    setVec3(*addElement(*element, "COM_local_position"), body.com_offset);
    addValue(*element, "Mass", "value", xmlNumber(body.mass));
    XMLElement* dimension = addElement(*element, "Dimension");
    if (body.shape == BodyShape::Box || !(body.half_extents == defaults.half_extents)) setVec3(*dimension, body.half_extents);
    if (body.shape == BodyShape::Sphere || body.radius != defaults.radius)
      dimension->SetAttribute("radius", xmlNumber(body.radius).c_str());
    if (!(body.colour == defaults.colour)) {
      XMLElement* colour = addElement(*element, "Colour");
      colour->SetAttribute("r", xmlNumber(body.colour.r).c_str());
      colour->SetAttribute("g", xmlNumber(body.colour.g).c_str());
      colour->SetAttribute("b", xmlNumber(body.colour.b).c_str());
    }
    if (body.is_static) addValue(*element, "Static", "value", "true");
  }
  XMLElement* hinges = addElement(*root, "Revolute_Joints");
  hinges->SetAttribute("number_of_revolute_joints", static_cast<std::uint64_t>(structure.hinges.size()));
  for (const HingeJoint& hinge : structure.hinges) {
    XMLElement* element = addElement(*hinges, "Joint");
    addValue(*element, "Name", "value", hinge.name);
    XMLElement* actors = addElement(*element, "Actors");
    actors->SetAttribute("actor0", hinge.body0.c_str());
    actors->SetAttribute("actor1", hinge.body1.c_str());
    setVec3(*addElement(*element, "Anchor"), hinge.anchor);
    setVec3(*addElement(*element, "Axis"), hinge.axis);
    XMLElement* limits = addElement(*element, "Limits");
    limits->SetAttribute("low", xmlNumber(hinge.limit_low_deg).c_str());
    limits->SetAttribute("high", xmlNumber(hinge.limit_high_deg).c_str());
    addValue(*element, "Max_force", "value", xmlNumber(hinge.max_force));
  }
  XMLElement* fixed = addElement(*root, "Fixed_Joints");
  fixed->SetAttribute("number_of_fixed_joints", static_cast<std::uint64_t>(structure.fixed_joints.size()));
  for (const FixedJoint& joint : structure.fixed_joints) {
    XMLElement* element = addElement(*fixed, "Joint");
    if (!joint.name.empty()) addValue(*element, "Name", "value", joint.name);
    XMLElement* actors = addElement(*element, "Actors");
    actors->SetAttribute("actor0", joint.body0.c_str());
    actors->SetAttribute("actor1", joint.body1.c_str());
  }
}

}  // namespace gac::io
