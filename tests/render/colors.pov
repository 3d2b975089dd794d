// colors: the POV-Ray twin of colors.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <4, -11, 6>;
#declare T = <0, 0, 0.5>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(35 / 2)) up U
         right R * image_width / image_height }
light_source { <-3, -8, 10> color rgb <1, 1, 1> }
background { rgb <0.1, 0.1, 0.1> }
sphere { 0, 1 pigment { srgb <255, 165, 0> / 255 } translate <-2.5, 0, 0> }
box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> pigment { srgb <48, 128, 192> / 255 } }
cylinder { <0, 0, 0>, <0, 0, 2>, 0.8 pigment { srgb <0.2, 0.5, 0.3> } translate <2.5, 0, -0.8> }
sphere { 0, 0.9 pigment { rgb <0.2, 0.5, 0.3> } finish { phong 0.4 } translate <0, 2.5, 0> }
