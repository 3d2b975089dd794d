// reflection: the POV-Ray twin of reflection.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <2, -9, 3.5>;
#declare T = <0, 0, 0.8>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(40 / 2)) up U
         right R * image_width / image_height }
light_source { <-3, -6, 10> color rgb <1, 1, 1> }
background { rgb <0.4, 0.5, 0.7> }
plane { z, 0 pigment { rgb <0.5, 0.5, 0.5> } finish { reflection 0.3 } }
sphere { 0, 1 pigment { rgb <0.1, 0.1, 0.1> } finish { reflection 0.8 phong 0.5 } translate <-1.3, 0, 1> }
sphere { 0, 1 pigment { rgb <0.6, 0.1, 0.1> } finish { reflection 0.6 } translate <1.3, 0, 1> }
sphere { 0, 0.6 pigment { rgb <0.2, 0.7, 0.3> } translate <0, 2.5, 0.6> }
