#include "scenario/overlay_json.h"

#include <stdexcept>

namespace teletwin {
namespace {
using nlohmann::json;
using namespace render;

json V(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json M(const Mat3& R) {
  return json::array({R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
}
json C(const Rgba& c) { return json::array({c[0], c[1], c[2], c[3]}); }

const json& Field(const json& j, const char* key) {
  if (!j.contains(key)) throw std::runtime_error(std::string("overlay entry lacks field '") + key + "'");
  return j.at(key);
}
Vec3 ToV(const json& j, const char* key) {
  const json& a = Field(j, key);
  if (!a.is_array() || a.size() != 3) throw std::runtime_error(std::string("overlay field '") + key + "' needs 3 numbers");
  return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
}
Mat3 ToM(const json& j, const char* key) {
  const json& a = Field(j, key);
  if (!a.is_array() || a.size() != 9) throw std::runtime_error(std::string("overlay field '") + key + "' needs 9 numbers");
  Mat3 R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = a[i].get<double>();
  return R;
}
Rgba ToC(const json& j) {
  const json& a = Field(j, "rgba");
  if (!a.is_array() || a.size() != 4) throw std::runtime_error("overlay field 'rgba' needs 4 numbers");
  return {a[0].get<float>(), a[1].get<float>(), a[2].get<float>(), a[3].get<float>()};
}

}  // namespace

json OverlaysToJson(const OverlayList& o) {
  json j = json::object();
  for (const auto& s : o.spheres) j["spheres"].push_back({{"p", V(s.p_World_m)}, {"r", s.radius_m}, {"rgba", C(s.rgba)}});
  for (const auto& s : o.segments)
    j["segments"].push_back({{"from", V(s.from_World_m)}, {"to", V(s.to_World_m)}, {"w", s.width_m},
                             {"shape", static_cast<int>(s.shape)}, {"rgba", C(s.rgba)}});
  for (const auto& a : o.arrows)
    j["arrows"].push_back({{"tail", V(a.tail_World_m)}, {"head", V(a.head_World_m)}, {"w", a.width_m}, {"rgba", C(a.rgba)}});
  for (const auto& b : o.boxes)
    j["boxes"].push_back({{"p", V(b.p_World_m)}, {"R", M(b.R_World_box)}, {"half", V(b.half_size_m)}, {"rgba", C(b.rgba)}});
  for (const auto& q : o.quads)
    j["quads"].push_back({{"p", V(q.p_World_m)}, {"R", M(q.R_World_quad)}, {"hx", q.half_x_m}, {"hy", q.half_y_m}, {"rgba", C(q.rgba)}});
  for (const auto& t : o.texts)
    j["texts"].push_back({{"corner", static_cast<int>(t.corner)}, {"text", t.text}, {"text2", t.text2}});
  for (const auto& g : o.ghosts) j["ghosts"].push_back({{"qpos", g.qpos}, {"rgba", C(g.rgba)}});
  return j;
}

OverlayList OverlaysFromJson(const json& j) {
  OverlayList o;
  auto list = [&](const char* key) -> const json& {
    static const json empty = json::array();
    return j.contains(key) ? j.at(key) : empty;
  };
  for (const auto& s : list("spheres")) o.spheres.push_back({ToV(s, "p"), Field(s, "r").get<double>(), ToC(s)});
  for (const auto& s : list("segments"))
    o.segments.push_back({ToV(s, "from"), ToV(s, "to"), Field(s, "w").get<double>(),
                          static_cast<OverlaySegment::Shape>(Field(s, "shape").get<int>()), ToC(s)});
  for (const auto& a : list("arrows")) o.arrows.push_back({ToV(a, "tail"), ToV(a, "head"), Field(a, "w").get<double>(), ToC(a)});
  for (const auto& b : list("boxes")) o.boxes.push_back({ToV(b, "p"), ToM(b, "R"), ToV(b, "half"), ToC(b)});
  for (const auto& q : list("quads"))
    o.quads.push_back({ToV(q, "p"), ToM(q, "R"), Field(q, "hx").get<double>(), Field(q, "hy").get<double>(), ToC(q)});
  for (const auto& t : list("texts"))
    o.texts.push_back({static_cast<OverlayText::Corner>(Field(t, "corner").get<int>()), Field(t, "text").get<std::string>(),
                       Field(t, "text2").get<std::string>()});
  for (const auto& g : list("ghosts")) o.ghosts.push_back({Field(g, "qpos").get<std::vector<double>>(), ToC(g)});
  return o;
}

json CameraToJson(const CameraSpec& c) {
  return {{"kind", static_cast<int>(c.kind)}, {"name", c.name}, {"lookat", V(c.lookat_World_m)},
          {"distance", c.distance_m}, {"azimuth", c.azimuth_rad}, {"elevation", c.elevation_rad},
          {"p", V(c.p_World_cam_m)}, {"R", M(c.R_World_cam)}, {"fovy", c.fovy_rad}};
}

CameraSpec CameraFromJson(const json& j) {
  CameraSpec c;
  c.kind = static_cast<CameraSpec::Kind>(Field(j, "kind").get<int>());
  c.name = Field(j, "name").get<std::string>();
  c.lookat_World_m = ToV(j, "lookat");
  c.distance_m = Field(j, "distance").get<double>();
  c.azimuth_rad = Field(j, "azimuth").get<double>();
  c.elevation_rad = Field(j, "elevation").get<double>();
  c.p_World_cam_m = ToV(j, "p");
  c.R_World_cam = ToM(j, "R");
  c.fovy_rad = Field(j, "fovy").get<double>();
  return c;
}

}  // namespace teletwin
