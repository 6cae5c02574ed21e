#pragma once
// Edits of MJCF text before MuJoCo compiles it. MuJoCo 2.2.2 has no model-editing
// API (mjSpec came with 3.x), so the few changes the sim layer makes to a scene
// (height-field size, geoms and textures left out of the physics model) are made to the XML.
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace rmpcatch::sim {

/// Sets (or adds) attributes of the first <tag ... name="name" ...> element;
/// the text is returned unchanged when there is no such element.
std::string setAttributes(std::string xml, const std::string& tag, const std::string& name,
                          const std::vector<std::pair<std::string, std::string>>& attrs);

/// Removes every <geom> element whose name attribute is in `names` (XML comments
/// are skipped). The names actually removed are added to `removed`.
std::string removeGeoms(const std::string& xml, const std::set<std::string>& names, std::set<std::string>* removed);

/// Removes every <texture> element and the texture attribute of every
/// <material> (comments skipped): the physics model draws nothing, and the
/// textures were most of its size (the sky box and the checkers, ~2 MB).
std::string removeTextures(const std::string& xml);

/// The file attributes of the <include> elements, in document order (comments skipped).
std::vector<std::string> includedFiles(const std::string& xml);

}  // namespace rmpcatch::sim
