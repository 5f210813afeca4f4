// Internal functions' names and parameter counts (POV-Ray 3.7 functions.inc / vm/fnintern.cpp).
#include "scene/function.hpp"

namespace pov::fn {

namespace {
struct InternalInfo {
    const char* name;
    int extra;  // parameters after x, y, z
};
constexpr InternalInfo kInternal[] = {
    {"f_algbr_cyl1", 5},  // 0
    {"f_algbr_cyl2", 5},  // 1
    {"f_algbr_cyl3", 5},  // 2
    {"f_algbr_cyl4", 5},  // 3
    {"f_bicorn", 2},  // 4
    {"f_bifolia", 2},  // 5
    {"f_blob", 5},  // 6
    {"f_blob2", 4},  // 7
    {"f_boy_surface", 2},  // 8
    {"f_comma", 1},  // 9
    {"f_cross_ellipsoids", 4},  // 10
    {"f_crossed_trough", 1},  // 11
    {"f_cubic_saddle", 1},  // 12
    {"f_cushion", 1},  // 13
    {"f_devils_curve", 1},  // 14
    {"f_devils_curve_2d", 6},  // 15
    {"f_dupin_cyclid", 6},  // 16
    {"f_ellipsoid", 3},  // 17
    {"f_enneper", 1},  // 18
    {"f_flange_cover", 4},  // 19
    {"f_folium_surface", 3},  // 20
    {"f_folium_surface_2d", 6},  // 21
    {"f_glob", 1},  // 22
    {"f_heart", 1},  // 23
    {"f_helical_torus", 10},  // 24
    {"f_helix1", 7},  // 25
    {"f_helix2", 7},  // 26
    {"f_hex_x", 1},  // 27
    {"f_hex_y", 1},  // 28
    {"f_hetero_mf", 6},  // 29
    {"f_hunt_surface", 1},  // 30
    {"f_hyperbolic_torus", 3},  // 31
    {"f_isect_ellipsoids", 4},  // 32
    {"f_kampyle_of_eudoxus", 3},  // 33
    {"f_kampyle_of_eudoxus_2d", 6},  // 34
    {"f_klein_bottle", 1},  // 35
    {"f_kummer_surface_v1", 1},  // 36
    {"f_kummer_surface_v2", 4},  // 37
    {"f_lemniscate_of_gerono", 1},  // 38
    {"f_lemniscate_of_gerono_2d", 6},  // 39
    {"f_mesh1", 5},  // 40
    {"f_mitre", 1},  // 41
    {"f_nodal_cubic", 1},  // 42
    {"f_odd", 1},  // 43
    {"f_ovals_of_cassini", 4},  // 44
    {"f_paraboloid", 1},  // 45
    {"f_parabolic_torus", 3},  // 46
    {"f_ph", 0},  // 47
    {"f_pillow", 1},  // 48
    {"f_piriform", 1},  // 49
    {"f_piriform_2d", 7},  // 50
    {"f_poly4", 5},  // 51
    {"f_polytubes", 6},  // 52
    {"f_quantum", 1},  // 53
    {"f_quartic_paraboloid", 1},  // 54
    {"f_quartic_saddle", 1},  // 55
    {"f_quartic_cylinder", 3},  // 56
    {"f_r", 0},  // 57
    {"f_ridge", 6},  // 58
    {"f_ridged_mf", 6},  // 59
    {"f_rounded_box", 4},  // 60
    {"f_sphere", 1},  // 61
    {"f_spikes", 5},  // 62
    {"f_spikes_2d", 4},  // 63
    {"f_spiral", 6},  // 64
    {"f_steiners_roman", 1},  // 65
    {"f_strophoid", 4},  // 66
    {"f_strophoid_2d", 7},  // 67
    {"f_superellipsoid", 2},  // 68
    {"f_th", 0},  // 69
    {"f_torus", 2},  // 70
    {"f_torus2", 3},  // 71
    {"f_torus_gumdrop", 1},  // 72
    {"f_umbrella", 1},  // 73
    {"f_witch_of_agnesi", 2},  // 74
    {"f_witch_of_agnesi_2d", 6},  // 75
    {"f_noise3d", 0},  // 76
    {"f_pattern", 0},  // 77
    {"f_noise_generator", 1},  // 78
};
constexpr int kCount = int(sizeof kInternal / sizeof kInternal[0]);
}  // namespace

int internal_extra_params(int n) { return n >= 0 && n < kCount && n != 77 ? kInternal[n].extra : -1; }
const char* internal_name(int n) { return n >= 0 && n < kCount ? kInternal[n].name : ""; }

}  // namespace pov::fn
