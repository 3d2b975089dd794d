// spheres: the POV-Ray twin of spheres.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <6, -9, 5>;
#declare T = <0, 0, 0.5>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(35 / 2)) up U
         right R * image_width / image_height }
light_source { <8, -6, 12> color rgb <1, 1, 1> }
background { rgb <0.1, 0.15, 0.3> }
sphere { 0, 1.2 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { 0, 0.8 pigment { rgb <0.2, 0.7, 0.3> } translate <2.2, 0.8, 0.4> }
sphere { 0, 0.5 pigment { rgb <0.3, 0.4, 0.9> } translate <1.6, -1.4, 2.6> }
