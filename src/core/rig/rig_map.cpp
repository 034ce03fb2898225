#include "meo/core/rig/rig_map.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "meo/core/io/file_output.hpp"

namespace meo {
namespace {

using namespace canonical;

std::string normalise(const std::string& name) {
  const size_t colon = name.rfind(':');
  std::string s = colon == std::string::npos ? name : name.substr(colon + 1);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

RigMap make_map(const std::string& name, std::initializer_list<std::pair<int, std::vector<std::string>>> entries) {
  RigMap m;
  m.name = name;
  for (const auto& [joint, names] : entries) m.candidates[static_cast<size_t>(joint)] = names;
  return m;
}

std::vector<RigMap> make_builtins() {
  std::vector<RigMap> maps;
  maps.push_back(make_map("cc", {{kPelvis, {"CC_Base_Hip"}},
                                 {kLeftHip, {"CC_Base_L_Thigh"}},
                                 {kRightHip, {"CC_Base_R_Thigh"}},
                                 {kSpine1, {"CC_Base_Waist"}},
                                 {kLeftKnee, {"CC_Base_L_Calf"}},
                                 {kRightKnee, {"CC_Base_R_Calf"}},
                                 {kSpine2, {"CC_Base_Spine01"}},
                                 {kLeftAnkle, {"CC_Base_L_Foot"}},
                                 {kRightAnkle, {"CC_Base_R_Foot"}},
                                 {kSpine3, {"CC_Base_Spine02"}},
                                 {kLeftFoot, {"CC_Base_L_ToeBase"}},
                                 {kRightFoot, {"CC_Base_R_ToeBase"}},
                                 {kNeck, {"CC_Base_NeckTwist01"}},
                                 {kLeftCollar, {"CC_Base_L_Clavicle"}},
                                 {kRightCollar, {"CC_Base_R_Clavicle"}},
                                 {kHead, {"CC_Base_Head"}},
                                 {kLeftShoulder, {"CC_Base_L_Upperarm"}},
                                 {kRightShoulder, {"CC_Base_R_Upperarm"}},
                                 {kLeftElbow, {"CC_Base_L_Forearm"}},
                                 {kRightElbow, {"CC_Base_R_Forearm"}},
                                 {kLeftWrist, {"CC_Base_L_Hand"}},
                                 {kRightWrist, {"CC_Base_R_Hand"}}}));
  maps.push_back(make_map("daz", {{kPelvis, {"hip"}},
                                  {kLeftHip, {"lThigh"}},
                                  {kRightHip, {"rThigh"}},
                                  {kSpine1, {"abdomen"}},
                                  {kLeftKnee, {"lShin"}},
                                  {kRightKnee, {"rShin"}},
                                  {kLeftAnkle, {"lFoot"}},
                                  {kRightAnkle, {"rFoot"}},
                                  {kSpine3, {"chest"}},
                                  {kLeftFoot, {"lToe", "lFoot_End"}},
                                  {kRightFoot, {"rToe", "rFoot_End"}},
                                  {kNeck, {"neck"}},
                                  {kLeftCollar, {"lCollar"}},
                                  {kRightCollar, {"rCollar"}},
                                  {kHead, {"head"}},
                                  {kLeftShoulder, {"lShldr"}},
                                  {kRightShoulder, {"rShldr"}},
                                  {kLeftElbow, {"lForeArm"}},
                                  {kRightElbow, {"rForeArm"}},
                                  {kLeftWrist, {"lHand"}},
                                  {kRightWrist, {"rHand"}}}));
  // Two namings of the CMU 31-joint rig: (LeftUpLeg, LowerBack, Spine, Spine1, Neck, Neck1) and
  // (LeftHip, lowerback, Chest, Chest2, lowerneck, Neck, LeftCollar, LeftShoulder).
  maps.push_back(make_map("cmu31", {{kPelvis, {"Hips"}},
                                    {kLeftHip, {"LeftUpLeg", "LeftHip"}},
                                    {kRightHip, {"RightUpLeg", "RightHip"}},
                                    {kSpine1, {"LowerBack"}},
                                    {kLeftKnee, {"LeftLeg", "LeftKnee"}},
                                    {kRightKnee, {"RightLeg", "RightKnee"}},
                                    {kSpine2, {"Spine", "Chest"}},
                                    {kLeftAnkle, {"LeftFoot", "LeftAnkle"}},
                                    {kRightAnkle, {"RightFoot", "RightAnkle"}},
                                    {kSpine3, {"Spine1", "Chest2"}},
                                    {kLeftFoot, {"LeftToeBase", "LeftToe"}},
                                    {kRightFoot, {"RightToeBase", "RightToe"}},
                                    {kNeck, {"Neck1", "Neck"}},
                                    {kLeftCollar, {"LeftCollar", "LeftShoulder"}},
                                    {kRightCollar, {"RightCollar", "RightShoulder"}},
                                    {kHead, {"Head"}},
                                    {kLeftShoulder, {"LeftArm", "LeftShoulder"}},
                                    {kRightShoulder, {"RightArm", "RightShoulder"}},
                                    {kLeftElbow, {"LeftForeArm", "LeftElbow"}},
                                    {kRightElbow, {"RightForeArm", "RightElbow"}},
                                    {kLeftWrist, {"LeftHand", "LeftWrist"}},
                                    {kRightWrist, {"RightHand", "RightWrist"}}}));
  maps.push_back(make_map("bandai", {{kPelvis, {"Hips"}},
                                     {kLeftHip, {"UpperLeg_L"}},
                                     {kRightHip, {"UpperLeg_R"}},
                                     {kSpine1, {"Spine"}},
                                     {kLeftKnee, {"LowerLeg_L"}},
                                     {kRightKnee, {"LowerLeg_R"}},
                                     {kLeftAnkle, {"Foot_L"}},
                                     {kRightAnkle, {"Foot_R"}},
                                     {kSpine3, {"Chest"}},
                                     {kLeftFoot, {"Toes_L"}},
                                     {kRightFoot, {"Toes_R"}},
                                     {kNeck, {"Neck"}},
                                     {kLeftCollar, {"Shoulder_L"}},
                                     {kRightCollar, {"Shoulder_R"}},
                                     {kHead, {"Head"}},
                                     {kLeftShoulder, {"UpperArm_L"}},
                                     {kRightShoulder, {"UpperArm_R"}},
                                     {kLeftElbow, {"LowerArm_L"}},
                                     {kRightElbow, {"LowerArm_R"}},
                                     {kLeftWrist, {"Hand_L"}},
                                     {kRightWrist, {"Hand_R"}}}));
  maps.push_back(make_map("mixamo", {{kPelvis, {"Hips"}},
                                     {kLeftHip, {"LeftUpLeg"}},
                                     {kRightHip, {"RightUpLeg"}},
                                     {kSpine1, {"Spine"}},
                                     {kLeftKnee, {"LeftLeg"}},
                                     {kRightKnee, {"RightLeg"}},
                                     {kSpine2, {"Spine1"}},
                                     {kLeftAnkle, {"LeftFoot"}},
                                     {kRightAnkle, {"RightFoot"}},
                                     {kSpine3, {"Spine2"}},
                                     {kLeftFoot, {"LeftToeBase"}},
                                     {kRightFoot, {"RightToeBase"}},
                                     {kNeck, {"Neck"}},
                                     {kLeftCollar, {"LeftShoulder"}},
                                     {kRightCollar, {"RightShoulder"}},
                                     {kHead, {"Head"}},
                                     {kLeftShoulder, {"LeftArm"}},
                                     {kRightShoulder, {"RightArm"}},
                                     {kLeftElbow, {"LeftForeArm"}},
                                     {kRightElbow, {"RightForeArm"}},
                                     {kLeftWrist, {"LeftHand"}},
                                     {kRightWrist, {"RightHand"}}}));
  RigMap smpl;
  smpl.name = "smpl";
  static const char* kSmplNames[] = {"Pelvis",  "L_Hip",    "R_Hip",    "Spine1", "L_Knee",     "R_Knee",
                                     "Spine2",  "L_Ankle",  "R_Ankle",  "Spine3", "L_Foot",     "R_Foot",
                                     "Neck",    "L_Collar", "R_Collar", "Head",   "L_Shoulder", "R_Shoulder",
                                     "L_Elbow", "R_Elbow",  "L_Wrist",  "R_Wrist"};
  for (int j = 0; j < kJointCount; ++j) {
    smpl.candidates[static_cast<size_t>(j)] = {kSmplNames[j], kNames[static_cast<size_t>(j)]};
  }
  maps.push_back(smpl);
  return maps;
}

std::string joint_list(const std::vector<int>& joints) {
  std::string s;
  for (int j : joints) s += (s.empty() ? "" : ", ") + std::string(kNames[static_cast<size_t>(j)]);
  return s;
}

ResolvedRigMap resolve_partial(const RigMap& map, const Skeleton& skeleton, std::vector<int>* missing) {
  ResolvedRigMap r;
  r.name = map.name;
  std::vector<std::string> names;
  for (const Joint& j : skeleton.joints()) names.push_back(normalise(j.name));
  for (int c = 0; c < kJointCount; ++c) {
    r.source_joint[static_cast<size_t>(c)] = -1;
    for (const std::string& cand : map.candidates[static_cast<size_t>(c)]) {
      const auto it = std::find(names.begin(), names.end(), normalise(cand));
      if (it != names.end()) {
        r.source_joint[static_cast<size_t>(c)] = static_cast<int>(it - names.begin());
        break;
      }
    }
  }
  for (int c : required_canonical_joints()) {
    if (r.source_joint[static_cast<size_t>(c)] < 0) missing->push_back(c);
  }
  return r;
}

}  // namespace

int ResolvedRigMap::mapped_count() const {
  return static_cast<int>(std::count_if(source_joint.begin(), source_joint.end(), [](int s) { return s >= 0; }));
}

const std::vector<int>& required_canonical_joints() {
  static const std::vector<int> kRequired = {kPelvis,        kLeftHip,    kRightHip,   kLeftKnee,  kRightKnee,
                                             kLeftAnkle,     kRightAnkle, kNeck,       kHead,      kLeftShoulder,
                                             kRightShoulder, kLeftElbow,  kRightElbow, kLeftWrist, kRightWrist};
  return kRequired;
}

const std::vector<RigMap>& builtin_rig_maps() {
  static const std::vector<RigMap> kMaps = make_builtins();
  return kMaps;
}

Expected<RigMap> builtin_rig_map(const std::string& name) {
  std::string known;
  for (const RigMap& m : builtin_rig_maps()) {
    if (m.name == name) return m;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  return InvalidArgument("unknown rig '" + name + "'; built-in rigs are: " + known + " (or give a JSON rig map file)");
}

Expected<RigMap> parse_rig_map_json(const std::string& text, const std::string& name) {
  nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded()) return ParseError(name + ": not valid JSON");
  if (!doc.is_object()) return ParseError(name + ": a rig map must be a JSON object");
  if (!doc.contains("format") || !doc["format"].is_string() || doc["format"].get<std::string>() != "meo-rig-map") {
    return ParseError(name + ": field \"format\" must be \"meo-rig-map\"");
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int>() != 1) {
    return Unsupported(name + ": field \"version\" must be 1 (the only rig map version this library reads)");
  }
  if (!doc.contains("joints") || !doc["joints"].is_object()) {
    return ParseError(name + ": field \"joints\" must be an object of canonical name -> source joint name(s)");
  }
  RigMap map;
  if (doc.contains("name") && !doc["name"].is_string()) {
    return ParseError(name + ": field \"name\" must be a string");
  }
  map.name = doc.value("name", std::string("custom"));
  for (const auto& [key, value] : doc["joints"].items()) {
    const int c = find_joint(key);
    if (c < 0) {
      std::string all;
      for (const char* n : kNames) all += (all.empty() ? "" : ", ") + std::string(n);
      return ParseError(name + ": joints.\"" + key + "\" is not a canonical joint; canonical joints are: " + all);
    }
    auto& list = map.candidates[static_cast<size_t>(c)];
    if (value.is_string()) {
      list.push_back(value.get<std::string>());
    } else if (value.is_array()) {
      for (const auto& v : value) {
        if (!v.is_string()) return ParseError(name + ": joints.\"" + key + "\" must list joint names as strings");
        list.push_back(v.get<std::string>());
      }
    } else {
      return ParseError(name + ": joints.\"" + key + "\" must be a joint name or a list of names");
    }
  }
  return map;
}

Expected<RigMap> read_rig_map_json(const std::string& path) {
  // A regular file of at most 16 MiB (docs/LIMITS.md, "Files").
  constexpr std::uint64_t kMaxRigMapBytes = std::uint64_t{16} << 20;
  auto text = read_regular_file(path, kMaxRigMapBytes, "rig map");
  if (!text) return text.status();
  return parse_rig_map_json(*text, path);
}

Expected<ResolvedRigMap> resolve_rig_map(const RigMap& map, const Skeleton& skeleton) {
  std::vector<int> missing;
  ResolvedRigMap r = resolve_partial(map, skeleton, &missing);
  if (!missing.empty()) {
    return RigError("rig map '" + map.name + "' does not fit this skeleton: no joint found for " + joint_list(missing));
  }
  return r;
}

Expected<ResolvedRigMap> detect_rig(const Skeleton& skeleton) {
  ResolvedRigMap best_complete;
  bool found = false;
  std::vector<int> closest_missing;
  std::string closest_name;
  size_t fewest_missing = SIZE_MAX;
  for (const RigMap& m : builtin_rig_maps()) {
    std::vector<int> missing;
    ResolvedRigMap r = resolve_partial(m, skeleton, &missing);
    if (missing.empty()) {
      if (!found || r.mapped_count() > best_complete.mapped_count()) best_complete = r;
      found = true;
    } else if (missing.size() < fewest_missing) {
      fewest_missing = missing.size();
      closest_missing = missing;
      closest_name = m.name;
    }
  }
  if (found) return best_complete;
  std::string sample;
  for (int j = 0; j < std::min(skeleton.joint_count(), 12); ++j) {
    sample += (sample.empty() ? "" : ", ") + skeleton.joint(j).name;
  }
  if (skeleton.joint_count() > 12) sample += ", ...";
  return RigError("unknown rig: no built-in map fits (closest: '" + closest_name + "', which finds no joint for " +
                  joint_list(closest_missing) + "); the file's joints are " + sample +
                  "; describe the rig in a JSON rig map");
}

}  // namespace meo
