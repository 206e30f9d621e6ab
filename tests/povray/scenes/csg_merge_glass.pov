// csg_merge_glass: two overlapping glass spheres, as a union (left) and as a merge (right),
// in front of a checkered wall. The union keeps the surfaces inside the other sphere, which
// refract and reflect inside the glass; the merge drops them. Checks merge's surface
// culling together with refraction and the interior stack.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 0.5, -6> look_at <0, 0, 0> angle 48 }
light_source { <-3, 5, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane {
    z, 2
    pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.2, 0.3, 0.6> scale 0.5 }
    finish { ambient 0.3 diffuse 0.6 }
}
#declare GlassTexture = texture {
    pigment { color rgbf <1, 1, 1, 0.95> }
    finish { ambient 0 diffuse 0 reflection 0.05 phong 0.8 phong_size 100 }
}
union {
    sphere { <-0.4, 0, 0>, 0.7 }
    sphere { <0.4, 0, 0>, 0.7 }
    texture { GlassTexture }
    interior { ior 1.5 }
    translate <-1.3, 0, 0>
}
merge {
    sphere { <-0.4, 0, 0>, 0.7 }
    sphere { <0.4, 0, 0>, 0.7 }
    texture { GlassTexture }
    interior { ior 1.5 }
    translate <1.3, 0, 0>
}
