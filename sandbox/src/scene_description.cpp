#include "hierarch/sandbox/scene_description.hpp"

#include <fstream>
#include <limits>
#include <sstream>

#include "hierarch/io/json_writer.hpp"

namespace hierarch::sandbox {
namespace {

/// [x y z qx qy qz qw]
void writePose(JsonWriter& json, const Transform& pose) {
  const Eigen::Quaterniond q(pose.rotation);
  json.beginArray();
  for (int i = 0; i < 3; ++i) json.value(pose.translation[i]);
  json.value(q.x()).value(q.y()).value(q.z()).value(q.w());
  json.endArray();
}

void writeVector(JsonWriter& json, const Vector3& v) { json.array(v); }

void writeSceneObject(JsonWriter& json, const SceneObjectSpec& o) {
  json.beginObject().key("name").value(o.name).key("collision").value(o.collision);
  switch (o.type) {
    case SceneObjectSpec::Type::Plane:
      json.key("type").value("plane").key("normal");
      writeVector(json, o.normal);
      json.key("offset").value(o.offset);
      break;
    case SceneObjectSpec::Type::Box:
      json.key("type").value("box").key("size");
      writeVector(json, o.size);
      json.key("pose");
      writePose(json, o.pose);
      break;
    case SceneObjectSpec::Type::SpringTable: {
      const SpringTableSpec& t = o.table;
      json.key("type").value("spring_table").key("base");
      writeVector(json, t.base);
      json.key("top_size");
      writeVector(json, t.top_size);
      json.key("rest_height").value(t.rest_height);
      json.key("initial_height").value(t.initial_height >= 0.0 ? t.initial_height : t.rest_height);
      json.key("height_column").value("table_height_" + o.name);
      break;
    }
  }
  json.endObject();
}

void writeRobotCollider(JsonWriter& json, const RobotColliderSpec& c) {
  static const char* const kTypes[] = {"box", "sphere", "cylinder"};
  json.beginObject().key("frame").value(c.frame).key("type").value(kTypes[static_cast<int>(c.type)]);
  if (c.type == RobotColliderSpec::Type::Box) {
    json.key("size");
    writeVector(json, c.size);
  } else {
    json.key("radius").value(c.radius);
    if (c.type == RobotColliderSpec::Type::Cylinder) json.key("length").value(c.length);
  }
  json.key("pose");
  writePose(json, c.pose);
  json.endObject();
}

/// The URDF's text, or "" when the file cannot be read.
std::string urdfText(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeRobot(JsonWriter& json, const SceneDescription& s) {
  const ReplayChannels& c = s.channels;
  json.key("robot").beginObject();
  json.key("urdf_path").value(s.model->source);
  const std::string urdf = urdfText(s.model->source);
  json.key("urdf");
  if (urdf.empty())
    json.value(std::numeric_limits<double>::quiet_NaN());  // null
  else
    json.value(urdf);
  json.key("base").value(s.model->base == BaseType::Floating ? "floating" : "fixed");
  json.key("base_columns").beginArray();
  for (const std::string& col : c.base_columns) json.value(col);
  json.endArray().key("joints").beginArray();
  for (const auto& [joint, col] : c.joint_columns) json.beginObject().key("name").value(joint).key("column").value(col).endObject();
  json.endArray().endObject();
}

void writeChannels(JsonWriter& json, const ReplayChannels& c) {
  json.key("contacts").beginObject().key("slots").value(c.contact_slots).key("objects").beginArray();
  for (const std::string& o : c.contact_objects) json.value(o);
  json.endArray().endObject();
  json.key("tasks").beginArray();
  for (const ReplayChannels::TrackedTask& t : c.tracked_tasks)
    json.beginObject().key("name").value(t.task).key("frame").value(t.frame).key("has_target").value(t.has_target).endObject();
  json.endArray();
}

void writeSequence(JsonWriter& json, const SceneDescription& s) {
  json.key("phases").beginArray();
  for (const PhaseRecord& p : s.phases)
    json.beginObject().key("name").value(p.name).key("hierarchy").value(p.hierarchy).key("t_start").value(p.t_start)
        .key("t_end").value(p.t_end).endObject();
  json.endArray().key("states").beginArray();
  for (const SequencerState& st : s.scenario->states) json.value(st.name);
  json.endArray();
}

}  // namespace

std::string sceneDescriptionJson(const SceneDescription& s) {
  JsonWriter json;
  json.beginObject();
  json.key("format").value(1);
  json.key("scenario").value(s.scenario->name).key("solver").value(s.solver);
  json.key("control_period").value(s.control_period).key("sim_time").value(s.sim_time);
  writeRobot(json, s);
  json.key("scene").beginArray();
  for (const SceneObjectSpec& o : s.scenario->scene) writeSceneObject(json, o);
  json.endArray().key("robot_colliders").beginArray();
  for (const RobotColliderSpec& c : s.scenario->robot_colliders) writeRobotCollider(json, c);
  json.endArray();
  writeChannels(json, s.channels);
  writeSequence(json, s);
  json.endObject();
  return json.str() + "\n";
}

}  // namespace hierarch::sandbox
