// lights: the POV-Ray twin of lights.scad, written by hand.  The directional light is
// a parallel light placed far beyond the scene.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <5, -9, 5>;
#declare T = <0, 0, 0.8>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(38 / 2)) up U
         right R * image_width / image_height }
light_source { <4, -5, 7> color rgb <0.9, 0.85, 0.7> fade_distance 8 fade_power 2 }
light_source { <-6, -2, 3> color rgb <0.3, 0.3, 0.5> shadowless }
light_source { <0.3, -1, 0.6> * 1000 color rgb <0.4, 0.3, 0.2> parallel point_at <0, 0, 0> }
background { rgb <0.05, 0.05, 0.1> }
box { <-4, -4, -0.25>, <4, 4, 0.25> pigment { rgb <0.6, 0.6, 0.6> } translate <0, 0, -0.5> }
sphere { 0, 0.8 pigment { rgb <0.9, 0.9, 0.9> } finish { phong 0.8 } translate <-1, 0, 0.8> }
cylinder { <0, 0, 0>, <0, 0, 1.8>, 0.6 pigment { rgb <0.4, 0.6, 0.9> } finish { specular 0.5 }
           translate <1.3, 0.5, 0> }
