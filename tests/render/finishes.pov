// finishes: the POV-Ray twin of finishes.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <0, -10, 4>;
#declare T = <0, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(35 / 2)) up U
         right R * image_width / image_height }
light_source { <-4, -8, 9> color rgb <1, 1, 1> }
light_source { <6, -4, 2> color rgb <0.4, 0.4, 0.4> }
background { rgb <0.2, 0.25, 0.2> }
sphere { 0, 0.9 pigment { rgb <0.8, 0.2, 0.2> } finish { phong 1 phong_size 80 } translate <-3, 0, 0> }
sphere { 0, 0.9 pigment { rgb <0.2, 0.8, 0.2> } finish { specular 0.7 roughness 0.01 } translate <-1, 0, 0> }
sphere { 0, 0.9 pigment { rgb <0.9, 0.7, 0.1> }
         finish { phong 0.9 phong_size 20 specular 0.4 metallic 1 } translate <1, 0, 0> }
sphere { 0, 0.9 pigment { rgb <0.3, 0.4, 0.9> } finish { ambient 0.25 diffuse 0.8 brilliance 3 }
         translate <3, 0, 0> }
