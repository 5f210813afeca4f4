#pragma once
// The scene-language interpreter. Three layers share this class:
//  - token layer (token_stream.cpp, directives.cpp): replays tokens from a stack of
//    sources (files, macro bodies) and executes directives and macro calls as tokens
//    are fetched, the way POV-Ray's language is defined;
//  - expressions (expressions.cpp, functions.cpp): recursive descent over the tokens;
//  - scene items (textures.cpp, objects.cpp, scene_items.cpp): blocks -> pov::Scene.
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "parser/load_scene.hpp"
#include "scene/font.hpp"
#include "parser/token.hpp"
#include "parser/value.hpp"

namespace pov::parse {

std::string with_article(const char* noun);  // "a float", "an object"
// The spline a value holds (a declared spline or a spline function), else null.
const Spline* spline_of(const Val& v);

// Moves the patterned pigments and normals of every layer of `tex` by `t` (textures are kept in
// world space and follow the object they are on). Solid colours are left shared.
void transform_layers(Texture& tex, const Transform& t);
// POV-Ray's error for layering `above` over `below` when either is patterned (Link_Textures:
// only plain textures layer), or null when they may be layered (texture_bodies.cpp).
const char* layering_error(const Texture& below, const Texture& above);
// Moves the densities of media with the object they are in (parser/media.cpp).
void transform_media(std::vector<Media>& media, const Transform& t);

class Parser {
public:
    explicit Parser(const ParseOptions& options);
    Scene run(std::shared_ptr<SourceFile> main_file);

    // ---- token layer -----------------------------------------------------------
    Token next();                 // directives done, macros expanded, identifiers resolved
    const Token& peek();          // lookahead without side effects (directives/macros stay pending)
    void unget(Token t);          // give back a token returned by next()
    bool accept(char op);         // consume punctuation if it is next
    bool accept(Kw k);            // consume a keyword if it is next
    Token expect(char op, const char* context);
    Token expect(Kw k, const char* context);
    void optional_comma() { accept(','); }

    [[noreturn]] void error(const Token& t, const std::string& message) const;
    void warning(const Token& t, const std::string& message);
    void warning_once(const std::string& key, const Token& t, const std::string& message);
    void message(const std::string& text);
    // A feature povtrace does not implement yet, used at `t`: an error ("<feature> is not
    // supported yet<detail>") unless ParseOptions::unsupported_sink is set (check mode); then
    // it is reported there and the caller goes on with a placeholder.
    void unsupported(const Token& t, const std::string& feature, const std::string& detail = {}) const;
    void unsupported(const UnsupportedFeature& u) const;
    // The same where parsing cannot go on past the feature: in check mode it is reported and
    // parsing stops (CheckStopped).
    [[noreturn]] void unsupported_stop(const Token& t, const std::string& feature) const;

    // ---- expressions -------------------------------------------------------------
    Val parse_expression();                 // any value an expression can produce
    double parse_float();
    // A float that must be a whole number in [lo, hi] (counts, sizes, indices): anything else,
    // including inf/NaN and values beyond int, is an error at the expression's location.
    int parse_int(const char* what, long long lo, long long hi);
    // The same check for a float already evaluated (converting inf, NaN or a value beyond int
    // to int is undefined behaviour): truncated, as POV-Ray does, or an error at `where`.
    int whole(double v, const Token& where, const char* what, long long lo, long long hi) const;
    double parse_vector_component();        // a float where a bare '>' ends the value
    VecVal parse_vector_val();              // float promoted to a 3-vector
    Vec3 parse_vector3();
    Vec2 parse_vector2();
    RGBFT parse_color();                    // `color`/`rgb...`/identifier/vector/float
    std::string parse_string();
    bool starts_expression(const Token& t);  // could `t` begin a float/vector expression?
    bool starts_color(const Token& t);
    double optional_float(double fallback);  // a float if one follows, else fallback
    bool optional_bool();                    // `hollow [on|off|expr]` style flags
    Val parse_rvalue();                      // the right side of #declare / a macro argument
    // A file named in the scene (font, image), searched like #include: the current file's
    // folder, the scene's folder, +L folders, POV-Ray's include folder. Empty if not found.
    std::string find_file(const std::string& name) const;
    // The TrueType font at `path`, read once per parse (errors at `where`).
    std::shared_ptr<const font::Font> load_font(const std::string& path, const Token& where);
    bool utf8_strings() const { return utf8_; }
    // function { ... } / function(params) { ... } after the `function` keyword
    // (parser/function_body.cpp), and an SDL call F(...) of one, evaluated now.
    std::shared_ptr<const FunctionVal> parse_function(const Token& kw);
    Val call_function(const FunctionVal& f, const Token& name);
    // spline { ... } after the keyword, as a one-parameter vector function, and a call S(...)
    // of one in SDL (parser/splines.cpp).
    std::shared_ptr<const FunctionVal> parse_spline_block(const Token& kw);
    Val call_spline(const Spline& s, const Token& name);
    int noise_generator() const { return scene_.settings.noise_generator; }
    Val primary_value() { return parse_primary(); }  // one operand, no operators after it

private:
    friend struct DepthGuard;

    // token sources
    struct Source {
        const SourceFile* file = nullptr;
        std::size_t pos = 0, end = 0;
        bool is_macro = false;
        std::size_t cond_depth = 0;  // conds_.size() when the source was entered
        Token opened_by;             // #include / macro call token, for messages
    };
    struct Pending {
        Token tok;
        bool processed = false;
    };
    enum class CondKind { If, Switch, While, For };
    struct Cond {
        CondKind kind = CondKind::If;
        std::size_t source = 0, pos = 0;  // loop restart point (While: the condition; For: the body)
        std::string var;                   // For
        double end = 0, step = 1;
        Token where;
    };
    enum class SkipStop { End, Else, ElseIf, Case, Range, Break };

    Token raw_next();  // pending tokens first, then sources; no processing
    Token source_next();
    void leave_source();
    void process_directive(const Token& t);
    void resolve(Token& t);
    void index_array(Token& t);
    void invoke_macro(const Token& name);
    ValuePtr parse_macro_argument(const Token& macro);
    SkipStop skip_until(bool stop_at_else, bool stop_at_case, Token* stop_token);
    void directive_declare(const Token& t, bool local);
    void directive_if(const Token& t, Kw kind);
    void directive_while(const Token& t, std::size_t source, std::size_t pos);
    void directive_for(const Token& t);
    void directive_switch(const Token& t);
    void directive_macro(const Token& t);
    void directive_include(const Token& t);
    void directive_end(const Token& t);
    void directive_default();
    bool switch_matches(const Token& t, Kw kind, double value);
    // `with_inc`: also try `name.inc`, as #include does
    std::string find_include(const std::string& name, const SourceFile* from, bool with_inc = true) const;

    // file I/O (file_io.cpp)
    void directive_fopen();
    void directive_fclose();
    void directive_read(const Token& t);
    void directive_write();
    bool may_write(const std::string& name) const;
    std::string find_data_file(const std::string& name, const SourceFile* from) const;
    std::shared_ptr<FileVal> file_of(const Token& id);
    void close_file(const std::string& id);
    bool read_data_value(FileVal& f, Val& out);

    // symbol tables: [0] global, then one per include file / macro call
    std::vector<std::unordered_map<std::string, ValuePtr>> scopes_;
    ValuePtr lookup(const std::string& name) const;
    // depth: the number of scopes open when the directive began (default: all). A value
    // parsed after it may run a macro body that opens scopes; as in POV-Ray, the name is
    // bound in, or looked up from, the scopes that were open at the directive.
    void assign(const std::string& name, ValuePtr v, bool local,
                std::size_t depth = static_cast<std::size_t>(-1));

    // expressions
    // the shared precedence ladder (parser/precedence_ladder.hpp) over SDL values
    friend struct SdlLadderOps;
    Val parse_ternary();
    Val parse_additive();
    Val parse_postfix();
    Val parse_primary();
    Val parse_vector_literal(const Token& open);
    Val parse_color_keyword(const Token& kw);
    Val parse_builtin(const Token& kw);
    Val parse_array_decl(const Token& kw);
    void parse_array_init(ArrayVal& a, std::size_t dim, std::size_t& index, const Token& where);
    Val member(const Val& v, const Token& name);
    double to_float(const Val& v, const Token& where) const;
    VecVal to_vec(const Val& v, const Token& where) const;
    std::string to_string(const Val& v, const Token& where) const;
    double checked(double r, const Token& where, const char* fname) const;

    // textures (textures.cpp)
public:
    std::shared_ptr<const Pigment> parse_pigment_block(const Pigment& base);
    std::shared_ptr<const Finish> parse_finish_block(const Finish& base);
    std::shared_ptr<const NormalPerturbation> parse_normal_block(const NormalPerturbation* base);
    std::shared_ptr<const Texture> parse_texture_block();
    std::shared_ptr<const Interior> parse_interior_block();
    // media.cpp: media{ ... } and density{ ... } (a density is a pigment whose colour
    // scales the media coefficients); density_map is allowed while density_mode_ is set.
    Media parse_media_block();
    // photons.cpp: the photons{} blocks of global_settings, objects and lights
    void parse_global_photons(const Token& kw);
    void parse_object_photons(ObjectPhotons& op);
    void parse_light_photons(LightPhotons& lp);
    std::shared_ptr<const Pigment> parse_density_block();
    bool density_mode_ = false;
    std::shared_ptr<const MaterialVal> parse_material_block();
    std::shared_ptr<const ColorMap> parse_color_map_block();
    std::shared_ptr<const Texture> parse_layered_texture();  // texture{..} [texture{..}]...
    Transform parse_transform_block();
    // patterns (patterns.cpp; the bodies: pigments.cpp, normals.cpp, texture_bodies.cpp;
    // the maps: blend_maps.cpp; shared templates: pattern_bodies.hpp)
    bool parse_pattern_keyword(const Token& t, Pattern& pat);
    bool parse_pattern_modifier(const Token& t, Pattern& pat);
    Warp parse_warp_block(const Token& kw);
    void parse_slope(SlopeParams& s);
    void parse_density_file(Pattern& pat);
    void parse_tiles(Texture& tex);
    void parse_material_map(const Token& kw, Texture& tex);  // parser/material_map.cpp
    std::shared_ptr<const tex::ImageMap> parse_function_image(const Token& kw);  // parser/function_image.cpp
    std::shared_ptr<const tex::ImageMap> parse_image_file(const Token& kw, PatternType type);  // parser/images.cpp
    void parse_object_pattern(const Token& kw, Pattern& pat);  // object_pattern.cpp
    void close_object_pattern(const Pattern& pat);
    // image_map/bump_map/image_pattern { ... } (images.cpp); a bump_map's bump_size goes to
    // image_bump_size_
    // `materials`: material_map's textures, read where they appear in the block
    void parse_image_block(const Token& kw, Pattern& pat, std::vector<std::shared_ptr<const Texture>>* materials = nullptr);
    // `entry`: the contents of a map entry, up to (not including) its `]`; else a block body
    // up to and including its `}`.
    void parse_pigment_body(Pigment& p, bool entry);
    void parse_pigment_list(Pigment& p, int count);
    void parse_normal_body(NormalPerturbation& n, bool entry);
    void parse_texture_body(Texture& t, bool entry);
    // `weights`: average's entries, whose value (a weight, default 1) may be left out
    template <class F> void parse_map_entries(const Token& open, const char* name, F&& item, bool weights = false);
    // #declare M = pigment_map/normal_map/texture_map/slope_map { ... }
    std::shared_ptr<const BlendMapVal> parse_blend_map_value(const Token& kw);
    void skip_to_entry_end();
    bool next_body_token(Token& t, bool entry);
    void skip_body(bool entry);
    template <class T> bool take_declared(const Token& t, T& value);
    template <class E, class F>
    void parse_map_block(const char* name, BlendMapVal::Kind kind, std::vector<E> BlendMapVal::*member,
                         std::vector<E>& out, F&& entry, bool weights = false);
    std::shared_ptr<const Pigment> parse_pigment_entry();
    std::shared_ptr<const NormalPerturbation> parse_normal_entry();
    std::shared_ptr<const Texture> parse_texture_entry();
    bool parse_transform_item(const Token& t, Transform& out);  // translate/rotate/scale/matrix/transform
    void skip_block(const Token& keyword);                     // `{ ... }`, directives still run
    void skip_rest_of_block(int depth = 1);
    void skip_parenthesised(const Token& keyword);             // `( ... )`, nested ones included

    const Texture& default_texture() const { return *default_texture_; }
    TextureLayer default_layer() const { return default_texture_->layers.front(); }

    // objects (objects.cpp)
    std::shared_ptr<const ObjectVal> parse_object(const Token& kw);  // kw = the shape keyword
    bool is_object_keyword(Kw k) const;
    void apply_transform(ObjectVal& ov, const Transform& t);

private:
    void parse_object_modifiers(ObjectVal& ov, Kw shape);
    bool parse_object_modifier(const Token& t, ObjectVal& ov, Kw shape);
    bool parse_object_modifier_inner(const Token& t, ObjectVal& ov, Kw shape);
    void parse_mesh(ObjectVal& ov, const Token& kw);
    bool mesh_from_identifier(ObjectVal& ov, const Token& kw);
    // mesh_camera { ... } in a camera block (parser/mesh_camera.cpp)
    std::shared_ptr<const MeshCamera> parse_mesh_camera(const Token& kw);
    void parse_mesh2(ObjectVal& ov, const Token& kw);
    void parse_csg(ObjectVal& ov, const Token& kw, CsgOp op);
    std::shared_ptr<const ObjectVal> parse_light(const Token& kw);
    std::shared_ptr<const ObjectVal> parse_light_group(const Token& kw);  // parser/light_group.cpp
    int next_light_group_ = 0;
    void set_object_pigment(Object& o, const Token& t);
    void set_object_finish(Object& o, const Token& t);
    void set_object_normal(Object& o, const Token& t);
    void check_supported(const Object& o) const;
    void check_texture(const Texture* t) const;
    void check_media(const std::vector<Media>& media) const;
    void warn_media_not_hollow(const Object& o, const Interior* parent_interior, bool parent_hollow);
    std::string line_at(const SourceLoc& where) const;

    // scene items (scene_items.cpp)
    void parse_camera(const Token& kw);
    std::shared_ptr<const CameraSpec> parse_camera_block();
    void parse_background();
    // sky_sphere / fog / rainbow { ... } after the keyword (parser/atmosphere.cpp)
    std::shared_ptr<const AtmosphereVal> parse_sky_sphere_block();
    std::shared_ptr<const AtmosphereVal> parse_fog_block();
    std::shared_ptr<const AtmosphereVal> parse_rainbow_block();
    void add_atmosphere(const Token& kw, const AtmosphereVal& item);
    void parse_global_settings();
    // radiosity { ... } in global_settings; an object's radiosity { importance } (radiosity.cpp)
    void parse_radiosity_settings();
    float parse_radiosity_importance();
    void add_top_level(std::shared_ptr<const ObjectVal> ov);
    void promote_old_finish(Object& o, const std::shared_ptr<const Texture>& parent_texture,
                            const std::shared_ptr<const Interior>& parent_interior);
    void parse_top_level();

    const ParseOptions& options_;
    std::optional<double> image_bump_size_;
    std::map<std::string, std::shared_ptr<const tex::ImageMap>> image_files_;  // read once: path + decoding
    std::map<std::string, std::shared_ptr<const tex::DensityFile>> density_files_;  // df3 files, read once
    bool noise_generator_given_ = false;  // global_settings noise_generator written
public:
    bool no_less_than_ = false;  // '<' after a float starts a vector, not a comparison
private:
    std::map<std::string, std::shared_ptr<SourceFile>> files_;  // every file read, kept alive
    std::map<std::string, std::shared_ptr<const font::Font>> fonts_;  // text fonts by path
    bool utf8_ = false;  // global_settings { charset utf8 }
    std::vector<Source> sources_;
    std::deque<Pending> pending_;
    std::vector<Cond> conds_;
    // where the last token came from, for End tokens after the last source closed
    const SourceFile* last_file_ = nullptr;
    int last_line_ = 0, last_column_ = 0;
    int depth_ = 0;     // nesting of expressions and blocks
    std::uintptr_t stack_base_ = 0;    // frame address when run() started
    std::size_t stack_budget_ = 0;     // 0 = no bound on stack bytes (see max_stack_bytes)
    // The directive processed last (a loop's #while when it repeats): where a scene that
    // passes the memory budget (scene/memory_budget.hpp) is reported.
    struct Where {
        const SourceFile* file = nullptr;
        int line = 0, column = 0;
    } growing_;
    void note_growing(const Token& t) { growing_ = {t.file, t.line, t.column}; }
    [[noreturn]] void memory_limit_error() const;
    std::uint64_t tokens_fetched_ = 0;  // for ParseOptions::max_tokens
    // While a directive reads its own arguments, lookahead must not run the next
    // directive or macro (it could be in a branch not taken, or read a name the
    // directive is about to define). Inside blocks lookahead runs them, so that
    // `<1,2> #if (c) , #end` works as in POV-Ray.
    bool barrier_ = false;
    friend struct BarrierScope;
    // POV-Ray 3.7 reads comparisons, `&`, `|` and `?:` only inside parentheses (and in the
    // parenthesised argument lists of functions and #if/#while conditions); a float, vector or
    // #declare/macro value elsewhere is a sum of terms (source/backend/parser/express.cpp:
    // Parse_Float, Parse_Vector and Parse_Unknown_Vector stop at Parse_Rel_Factor; only '('
    // leads to Parse_Express). So in `cone { <0,0,0>, 0.75 <0,1,0>, 0.5 }` the '<' after the
    // complete float 0.75 starts the next vector instead of comparing.
    // False at the top of every value; true inside '(' and function argument lists.
    bool relations_ = false;
    friend struct RelationsScope;
    std::vector<std::uint32_t> rand_streams_;
    std::map<std::string, bool> warned_;
    bool seen_version_ = false;

    std::shared_ptr<const Texture> default_texture_;
    Scene scene_;
    bool have_camera_ = false;

};

struct BarrierScope {
    Parser& p;
    bool saved;
    BarrierScope(Parser& parser, bool on) : p(parser), saved(parser.barrier_) { p.barrier_ = on; }
    ~BarrierScope() { p.barrier_ = saved; }
    BarrierScope(const BarrierScope&) = delete;
    BarrierScope& operator=(const BarrierScope&) = delete;
};

struct RelationsScope {
    Parser& p;
    bool saved;
    RelationsScope(Parser& parser, bool on) : p(parser), saved(parser.relations_) { p.relations_ = on; }
    ~RelationsScope() { p.relations_ = saved; }
    RelationsScope(const RelationsScope&) = delete;
    RelationsScope& operator=(const RelationsScope&) = delete;
};

// Limits nesting so that pathological input ends in an error, not a stack overflow.
struct DepthGuard {
    static constexpr int kMaxDepth = 1000;
    Parser& p;
    DepthGuard(Parser& parser, const Token& where) : p(parser) {
        if (++p.depth_ > kMaxDepth) {
            --p.depth_;
            p.error(where, "nesting too deep (more than " + std::to_string(kMaxDepth) + " levels)");
        }
        if (p.stack_budget_ != 0) {
            const auto here = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
            const std::uintptr_t used = here < p.stack_base_ ? p.stack_base_ - here : here - p.stack_base_;
            if (used > p.stack_budget_) {
                --p.depth_;
                const bool mb = p.stack_budget_ >= (std::size_t(1) << 20);
                p.error(where, "nesting too deep (the parser's stack use passed " +
                                   std::to_string(mb ? p.stack_budget_ >> 20 : p.stack_budget_ >> 10) +
                                   (mb ? " MB)" : " KB)"));
            }
        }
    }
    ~DepthGuard() { --p.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
};

}  // namespace pov::parse
