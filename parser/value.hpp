#pragma once
// Values an identifier can hold, and that expressions and blocks produce.
#include <array>
#include <iosfwd>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "parser/token.hpp"
#include "scene/atmosphere.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "scene/function.hpp"
#include "tracer/function/program.hpp"
#include "scene/object.hpp"

namespace pov::parse {

// Floats are promoted to vectors as POV-Ray does; a colour is a 5-component
// vector <r, g, b, filter, transmit>.
struct VecVal {
    std::array<double, 5> c{0, 0, 0, 0, 0};
    int n = 3;
    bool color = false;  // written as a colour (rgb..., color ...): missing components are 0
};

struct ArrayVal {
    std::vector<int> dims;
    std::vector<std::shared_ptr<Value>> items;  // row-major; null = not initialised
};

struct MacroDef {
    std::string name;
    std::vector<std::string> params;
    std::vector<bool> optional;
    const SourceFile* file = nullptr;
    std::size_t begin = 0, end = 0;  // body tokens [begin, end), without the closing #end
    SourceLoc where;
};

// An object (or a light_source, which POV-Ray treats as an object). Lights inside
// CSG travel with their parent's transforms and end up in Scene::lights.
struct ObjectVal {
    Object obj;
    std::vector<Light> lights;
    bool light_only = false;
    bool uv_mapping = false;  // the object's uv_mapping: textures given after it are uv-mapped
    // A shape the renderer cannot draw yet (e.g. a quadric from shapes.inc): declaring
    // it is fine, putting it (or a CSG containing it) into the scene is an error.
    // Every such shape below this object, in the order written (a render reports the first).
    std::vector<UnsupportedFeature> unsupported;
};

// A value of a kind not supported yet (function{}): an error when it is used.
struct UnsupportedVal {
    std::string what;
    SourceLoc where;
};

// A declared function (parser/function_body.cpp). `unsupported`: it uses something povtrace
// cannot evaluate yet (e.g. a pattern not drawn yet); declaring it is fine, using it is not.
struct FunctionVal {
    std::shared_ptr<const fn::Function> fn;
    std::string unsupported;
    SourceLoc where;
    mutable std::shared_ptr<const fn::Program> program;  // compiled on the first SDL call
};

// A declared pigment_map, normal_map, texture_map or slope_map.
struct BlendMapVal {
    enum class Kind { Pigment, Normal, Texture, Slope };
    Kind kind = Kind::Pigment;
    std::vector<Pigment::Entry> pigments;
    std::vector<NormalPerturbation::Entry> normals;
    std::vector<Texture::Entry> textures;
    std::vector<NormalPerturbation::SlopeEntry> slopes;
};

struct MaterialVal {
    std::shared_ptr<const Texture> texture;
    std::shared_ptr<const Texture> interior_texture;
    std::shared_ptr<const Interior> interior;
};

// A file opened by #fopen (parser/file_io.cpp). A file being read is tokenised when it is
// opened and read value by value; `pos` is the next token.
struct FileVal {
    std::string path;                    // for messages
    std::shared_ptr<SourceFile> data;    // read
    std::size_t pos = 0;
    std::shared_ptr<std::ofstream> out;  // write / append
};

// A declared sky_sphere, fog or rainbow (parser/atmosphere.cpp).
struct AtmosphereVal {
    std::variant<SkySphere, Fog, Rainbow> item;
};

// What an expression or block evaluates to. Big payloads sit behind shared pointers
// so that deeply nested expressions keep small stack frames.
using Val = std::variant<double, VecVal, std::string, std::shared_ptr<ArrayVal>,
                         std::shared_ptr<const Pigment>, std::shared_ptr<const Finish>,
                         std::shared_ptr<const NormalPerturbation>, std::shared_ptr<const Texture>,
                         std::shared_ptr<const Interior>, std::shared_ptr<const MaterialVal>,
                         std::shared_ptr<const ObjectVal>, std::shared_ptr<const Transform>,
                         std::shared_ptr<const CameraSpec>, std::shared_ptr<const MacroDef>,
                         std::shared_ptr<const ColorMap>, std::shared_ptr<const UnsupportedVal>,
                         std::shared_ptr<FileVal>, std::shared_ptr<const BlendMapVal>,
                         std::shared_ptr<const AtmosphereVal>, std::shared_ptr<const FunctionVal>,
                         std::shared_ptr<const Media>>;

// A named value in a symbol table.
struct Value {
    Val data;
    // `#declare deprecated [once] "message" Name = ...`
    std::string deprecated;
    bool deprecated_once = false;
    bool deprecated_warned = false;
};

using ValuePtr = std::shared_ptr<Value>;

const char* type_name(const Val& v);

}  // namespace pov::parse
