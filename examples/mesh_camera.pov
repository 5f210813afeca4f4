// mesh_camera with each distribution type, chosen by the clock (+K0 .. +K3):
// 0: two meshes, two rays per pixel (the second mesh half a pixel off: averaged);
// 1: two meshes whose faces count as one list (rays leave backwards: direction -z);
// 2: two meshes side by side (a stereo pair); 3: two smooth uv-mapped triangles.
// Only the top rows have faces in types 0-2 (each row sees a band of the whole view); the
// rest of the image traces no ray.
#version 3.7;
global_settings { assumed_gamma 1 }
// +K4 .. +K7: the same with focal blur (POV-Ray 3.7 moves no ray through the aperture of a
// mesh_camera: each blur sample takes its own sub-pixel position, and its number picks the
// mesh of type 0 (so no more samples than meshes) or offsets the face list of type 1).
#declare Mode = mod(clock, 4);
#declare Blur = (clock >= 4);
#declare W = 320;
#declare H = 240;
#declare Rows = 20;

// A fan of tiny triangles, one per face index f (column mod(f, Cols), row div(f, Cols)),
// each facing along the ray a pinhole camera would shoot through that cell.
#macro Fan(Cols, NRows, Dx, Dy, Flip)  // rows spread over the whole field of view
mesh {
  #local F = 0;
  #while (F < Cols * NRows)
    #local C = mod(F, Cols);
    #local R = div(F, Cols);
    #local D = vnormalize(<((C + 0.5 + Dx) / Cols - 0.5) * 1.33 * Cols / W, (0.5 - (R + 0.5 + Dy) / Rows), 1>);
    #local U = vnormalize(vcross(y, D));
    #local V = vcross(D, U);
    #local P = 0.01 * D;
    #if (Flip)
      triangle { P, P + U * 1e-4, P + V * 1e-4 }
    #else
      triangle { P, P + V * 1e-4, P + U * 1e-4 }
    #end
    #local F = F + 1;
  #end
}
#end

#switch (Mode)
#case (0) #declare M_a = Fan(W, Rows, 0, 0, 0) #declare M_b = Fan(W, Rows, 0.5, 0.5, 0) #break
#case (1) #declare M_a = Fan(W, Rows / 2, 0, 0, 1) #break
#case (2) #declare M_a = Fan(W / 2, Rows + 1, 0, 0, 0) #break
#end

camera {
  #switch (Mode)
  #case (0)
    mesh_camera { 2 0
      mesh { M_a translate <0, 1, -4> }
      mesh { M_b translate <0, 1, -4> }
    }
  #break
  #case (1)
    mesh_camera { 1 1
      mesh { M_a translate <0, 1, -4> }
      mesh { M_a rotate x * 10 translate <0, 1, -4> }
    }
    direction -z
  #break
  #case (2)
    mesh_camera { 1 2
      mesh { M_a translate <-0.2, 1, -4> }
      mesh { M_a translate <0.2, 1, -4> }
    }
  #break
  #else
    mesh_camera { 1 3
      mesh {
        smooth_triangle { <-0.665, 0.5, 0>, <-0.6, 0.45, 1>, <0.665, 0.5, 0>, <0.6, 0.45, 1>,
                          <0.665, -0.5, 0>, <0.6, -0.45, 1>
                          uv_vectors <0, 1>, <1, 1>, <1, 0> }
        smooth_triangle { <-0.665, 0.5, 0>, <-0.6, 0.45, 1>, <0.665, -0.5, 0>, <0.6, -0.45, 1>,
                          <-0.665, -0.5, 0>, <-0.6, -0.45, 1>
                          uv_vectors <0, 1>, <1, 0>, <0, 0> }
        translate <0.1, 1, -4>
      }
      smooth
    }
    location <0, 0, 0.5>   // z: the origin moves this far along the normal
  #end
  #if (Blur)
    aperture 0.4 focal_point <0, 1, 0> blur_samples (Mode = 0 ? 2 : 6) confidence 0.9 variance 1/256
  #end
}

light_source { <-5, 8, -6> rgb 1 }
background { rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.2> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 } }
sphere { <-2, 0.6, 1>, 0.6 pigment { rgb <0.2, 0.7, 0.3> } }
box { <1.5, 0, -0.5>, <2.5, 1.5, 0.5> pigment { rgb <0.9, 0.8, 0.2> } }
