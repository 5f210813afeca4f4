// gallery_includes.pov -- textures of POV-Ray's standard include files (textures.inc,
// stones1/2.inc via stones.inc, woods.inc, metals.inc, golds.inc, glass.inc) on a grid of
// spheres. Meant for: +W320 +H240 +A0.3 +AM1 +R3 -J.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "textures.inc"
#include "stones.inc"
#include "woods.inc"
#include "metals.inc"
#include "golds.inc"
#include "glass.inc"
camera { location <0, 14, -9> look_at <0, 0, 0.4> angle 46 }
background { rgb <0.25, 0.3, 0.4> }
light_source { <-10, 20, -12> rgb 1 }
light_source { <12, 15, -6> rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.7, rgb 0.5 } }
#declare T = array[48] {
  texture { pigment { Jade } }, texture { pigment { Red_Marble } }, texture { pigment { White_Marble } },
  texture { pigment { Blood_Marble } }, texture { pigment { Blue_Agate } }, texture { pigment { Sapphire_Agate } },
  texture { pigment { Brown_Agate } }, texture { pigment { Pink_Granite } },
  texture { PinkAlabaster }, texture { pigment { Cherry_Wood } }, texture { pigment { Pine_Wood } },
  texture { pigment { Dark_Wood } }, texture { pigment { Tan_Wood } }, texture { pigment { White_Wood } },
  texture { pigment { Tom_Wood } }, texture { pigment { DMFWood4 } },
  texture { Yellow_Pine }, texture { Rosewood }, texture { Sandalwood }, texture { pigment { Blue_Sky } },
  texture { pigment { Bright_Blue_Sky } }, texture { pigment { Clouds } }, texture { Brass_Texture }, texture { Gold_Metal },
  texture { T_Stone1 }, texture { T_Stone5 }, texture { T_Stone10 }, texture { T_Stone9 },
  texture { T_Stone23 }, texture { T_Stone25 }, texture { T_Stone30 }, texture { T_Stone35 },
  texture { T_Wood1 }, texture { T_Wood5 }, texture { T_Wood10 }, texture { T_Wood15 },
  texture { T_Wood20 }, texture { T_Wood25 }, texture { T_Wood30 }, texture { T_Wood35 },
  texture { T_Brass_3C }, texture { T_Copper_2B }, texture { T_Chrome_4D }, texture { T_Glass3 },
  texture { T_Gold_1A }, texture { T_Gold_5C }, texture { Polished_Chrome }, texture { Cork }
}
#for (I, 0, 47)
  sphere { <mod(I, 8) * 1.3 - 4.55, 0.6, 3.1 - div(I, 8) * 1.25>, 0.6 texture { T[I] } }
#end
