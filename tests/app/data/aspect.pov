// The camera's right vector follows image_width/image_height: a sphere stays round in any size.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 right x*image_width/image_height angle 60 }
sphere { 0, 1 pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }
