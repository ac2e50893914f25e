// JSON motion writer (schema in motion_io.h; the reader is motion_json_reader.cpp).
#include <nlohmann/json.hpp>

#include "han/validator/motion_io.h"

namespace han::validator {

using nlohmann::json;

std::string write_motion_json(const Motion& m, const std::vector<std::string>& joint_names) {
  json doc;
  doc["fps"] = m.fps;
  if (!joint_names.empty()) doc["joint_names"] = joint_names;
  json frames = json::array();
  for (const MotionFrame& f : m.frames) {
    json jf;
    jf["root_pos"] = f.root_pos;
    jf["root_quat_wxyz"] = f.root_quat_wxyz;
    jf["joints"] = f.joints;
    if (f.contacts) jf["contacts"] = std::array<int, 4>{(*f.contacts)[0], (*f.contacts)[1],
                                                        (*f.contacts)[2], (*f.contacts)[3]};
    frames.push_back(std::move(jf));
  }
  doc["frames"] = std::move(frames);
  return doc.dump() + "\n";
}

}  // namespace han::validator
