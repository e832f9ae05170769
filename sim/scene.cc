#include "sim/scene.h"

namespace footfall {

void Material::Serialize(Archive& a) {
  a.Visit("reflectivity", &reflectivity, Between(0, 1));
  std::vector<double> rgb{color_rgb.x(), color_rgb.y(), color_rgb.z()};
  a.Visit("color_rgb", &rgb, Between(0, 1), 3);
  color_rgb = {rgb[0], rgb[1], rgb[2]};
}

void GroundConfig::Serialize(Archive& a) { a.Visit("material", &material); }

void WallConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("from_m", &from_m);
  a.Visit("to_m", &to_m);
  a.Visit("height_m", &height_m, Positive());
  a.Visit("thickness_m", &thickness_m, Positive());
  a.Visit("material", &material);
  a.Require((to_m - from_m).norm() > 1e-6, "a wall needs from_m and to_m apart");
}

void BoxConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("center_m", &center_m);
  std::vector<double> size{size_m.x(), size_m.y(), size_m.z()};
  a.Visit("size_m", &size, Positive(), 3);
  size_m = {size[0], size[1], size[2]};
  a.Visit("yaw_deg", &yaw_deg, Between(-360, 360));
  a.Visit("elevation_m", &elevation_m, NonNegative());
  a.Visit("material", &material);
}

void PillarConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("center_m", &center_m);
  a.Visit("radius_m", &radius_m, Positive());
  a.Visit("height_m", &height_m, Positive());
  a.Visit("material", &material);
}

void FenceConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("from_m", &from_m);
  a.Visit("to_m", &to_m);
  a.Visit("height_m", &height_m, Positive());
  a.Visit("bar_spacing_m", &bar_spacing_m, Positive());
  a.Visit("bar_diameter_m", &bar_diameter_m, Positive());
  a.Visit("rail_height_m", &rail_height_m, NonNegative());
  a.Visit("material", &material);
  a.Require((to_m - from_m).norm() > 1e-6, "a fence needs from_m and to_m apart");
  a.Require(bar_spacing_m > bar_diameter_m,
            "bar_spacing_m must exceed bar_diameter_m (bars would overlap)",
            {{"bar_spacing_m", bar_spacing_m}, {"bar_diameter_m", bar_diameter_m}});
  a.Require(rail_height_m < height_m, "rail_height_m must be below height_m",
            {{"rail_height_m", rail_height_m}, {"height_m", height_m}});
}

void TreeConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.Visit("center_m", &center_m);
  a.Visit("trunk_radius_m", &trunk_radius_m, Positive());
  a.Visit("trunk_height_m", &trunk_height_m, Positive());
  a.Visit("crown_radius_m", &crown_radius_m, Positive());
  a.Visit("crown_height_m", &crown_height_m, Positive());
  a.Visit("foliage_transmittance", &foliage_transmittance, Between(0, 1));
  a.Visit("trunk_material", &trunk_material);
  a.Visit("crown_material", &crown_material);
  a.Require(crown_radius_m > trunk_radius_m, "crown_radius_m must exceed trunk_radius_m",
            {{"crown_radius_m", crown_radius_m}, {"trunk_radius_m", trunk_radius_m}});
}

void MeshConfig::Serialize(Archive& a) {
  a.Visit("name", &name);
  a.VisitPath("file", &file);
  a.Visit("pose", &pose);
  a.Visit("scale", &scale, Positive());
  a.Visit("material", &material);
  if (a.reading() && !file.empty()) {
    const std::string ext = file.extension().string();
    a.Require(ext == ".ply" || ext == ".obj" || ext == ".PLY" || ext == ".OBJ",
              "mesh file '" + file.string() + "' is neither .ply nor .obj");
  }
  a.Require(!file.empty(), "a mesh needs a file");
}

void SceneConfig::Serialize(Archive& a) {
  a.Visit("ground", &ground);
  a.Visit("walls", &walls);
  a.Visit("boxes", &boxes);
  a.Visit("pillars", &pillars);
  a.Visit("fences", &fences);
  a.Visit("trees", &trees);
  a.Visit("meshes", &meshes);
}

namespace {
template <class Element>
void Append(std::vector<StaticElement>* out, const std::vector<Element>& elements,
            const std::string& kind) {
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const int id = static_cast<int>(out->size()) + 1;
    out->push_back({id, kind,
                    elements[i].name.empty() ? kind + "#" + std::to_string(i) : elements[i].name});
  }
}
}  // namespace

std::vector<StaticElement> StaticIds(const SceneConfig& scene) {
  std::vector<StaticElement> out{{1, "ground", "ground"}};
  Append(&out, scene.walls, "wall");
  Append(&out, scene.boxes, "box");
  Append(&out, scene.pillars, "pillar");
  Append(&out, scene.fences, "fence");
  Append(&out, scene.trees, "tree");
  Append(&out, scene.meshes, "mesh");
  return out;
}

}  // namespace footfall
