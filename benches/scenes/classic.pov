// The classic benchmark scene (classic.toml) in POV-Ray's scene language, for
// scripts/bench.sh: the same spheres, floor, lights and recursion depth, one ray per pixel.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 ambient_light 0 }
// POV-Ray's angle is horizontal: 60° vertical at 16:9 is 2 atan(tan 30° · 16/9) = 91.49°.
// right -x flips POV-Ray's left-handed axes to raytree's right-handed ones.
camera { perspective location <0, 0, 0> look_at <0, 0, -1> right -x*16/9 up y angle 91.49 }
background { rgb <0.2, 0.7, 0.8> }
light_source { <-20, 20, 20> rgb 1.5 }
light_source { <30, 50, -25> rgb 1.8 }
light_source { <30, 20, 30> rgb 1.7 }
sphere { <-3, 0, -16>, 2
  texture { pigment { rgb <0.4, 0.4, 0.3> } finish { ambient 0 diffuse 0.6 phong 0.3 phong_size 50 reflection 0.1 } } }
sphere { <-1, -1.5, -12>, 2
  texture { pigment { rgbf <0.6, 0.7, 0.8, 0.8> } finish { ambient 0 diffuse 0 phong 0.5 phong_size 125 reflection 0.1 } }
  interior { ior 1.5 } }
sphere { <1.5, -0.5, -18>, 3
  texture { pigment { rgb <0.3, 0.1, 0.1> } finish { ambient 0 diffuse 0.9 phong 0.1 phong_size 10 } } }
sphere { <7, 5, -18>, 4
  texture { pigment { rgb <1, 1, 1> } finish { ambient 0 diffuse 0 phong 1 phong_size 1425 reflection 0.8 } } }
box { <-10, -4.001, -30>, <10, -4, -10>
  texture { pigment { checker rgb <0.3, 0.3, 0.3> rgb <0.3, 0.2, 0.1> scale 2 } finish { ambient 0 diffuse 1 } } }
