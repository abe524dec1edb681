// MTL materials as glTF metallic-roughness materials (the OBJ loader's step 2). The mapping
// follows the established importers (Blender's OBJ importer for the numbers, three.js's
// MTLLoader and assimp for the maps) and is tabled in docs/model-rendering.md:
//   Kd → base colour of a dielectric (metallic 0), Kd × map_Kd;
//   Ns → roughness = 1 − sqrt(clamp(Ns, 0, 1000)/1000)  (Blender's importer), Pr overrides it;
//   Pm → metallic; map_Pr (into G) and map_Pm (into B) → one metallic-roughness texture;
//   Ks → specular factor = clamp(2·mean(Ks), 0, 1): Blender's Principled "Specular" is mean(Ks),
//        whose 0.5 is glTF's 4 % dielectric reflectance (F0 = 0.08·specular);
//   d → alpha (tinyobjloader turns Tr into d = 1 − Tr; d wins when both are given);
//   Ke → emissive factor, map_Ke → emissive texture;
//   norm → normal texture; map_Bump / bump → normal texture with -bm as its scale (Blender's
//        importer reads it as a tangent-space normal map too); a grey map_Bump is a height map,
//        which is not used (a warning says so).
#pragma once

#include "scenes/model/model.h"

#include <tiny_obj_loader.h>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rk::detail {

// The statements that a material of an MTL library names (its lines' first words), by material
// name: tinyobjloader's defaults cannot tell "Pr 0" from no Pr at all.
using MtlStatements = std::map<std::string, std::set<std::string>>;
void scan_mtl_statements(const std::string& mtl_text, MtlStatements& out);

// Converts every material into model.materials, loading textures into model.textures (each
// file once per colour space). `directory_of_material` gives the directory that a material's
// texture paths are relative to; `warn` receives one-line warnings.
void convert_mtl_materials(const std::vector<tinyobj::material_t>& sources, const MtlStatements& statements,
                           const std::function<std::string(const std::string&)>& directory_of_material,
                           const std::function<void(const std::string&)>& warn, Model& model);

}  // namespace rk::detail
