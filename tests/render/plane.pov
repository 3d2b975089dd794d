// plane: the POV-Ray twin of plane.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <1, -12, 3>;
#declare T = <0, 0, 1>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(40 / 2)) up U
         right R * image_width / image_height }
light_source { <-5, -3, 9> color rgb <1, 1, 1> }
background { rgb <0.5, 0.6, 0.8> }
plane { z, 0 pigment { rgb <0.7, 0.7, 0.6> } }
sphere { 0, 1 pigment { rgb <0.8, 0.2, 0.2> } translate <0, 0, 1.2> }
