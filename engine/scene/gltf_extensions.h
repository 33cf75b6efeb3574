// The glTF extensions Versor draws. A file that requires another is refused (gltf_structure.cpp);
// one that only uses another is drawn without it, with one warning naming them (gltf_import.cpp).
#pragma once

#include <string>
#include <vector>

namespace versor::gltf {

// The extensions Versor implements, drawn as their specifications say.
const std::vector<std::string>& drawn_extensions();
bool drawn_extension(const std::string& name);

// The one warning for the file's extensionsUsed that Versor does not draw ("" when none).
std::string undrawn_extensions_warning(const std::string& file,
                                       const std::vector<std::string>& used);

}  // namespace versor::gltf
