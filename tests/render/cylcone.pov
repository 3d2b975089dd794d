// cylcone: the POV-Ray twin of cylcone.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <3, -10, 6>;
#declare T = <0, 0, 1.2>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(32 / 2)) up U
         right R * image_width / image_height }
light_source { <-6, -8, 10> color rgb <1, 1, 1> }
background { rgb <0.3, 0.3, 0.3> }
cylinder { <0, 0, 0>, <0, 0, 3>, 1 pigment { rgb <0.2, 0.6, 0.8> } translate <-2, 0, 0> }
cone { <0, 0, 0>, 1.2, <0, 0, 2.5>, 0.4 pigment { rgb <0.8, 0.3, 0.6> } translate <0.5, 0.5, 0> }
cone { <0, 0, 0>, 0.8, <0, 0, 2>, 0 pigment { rgb <0.9, 0.8, 0.3> }
       rotate <0, 20, 0> translate <2.6, -0.6, 0.2> }
