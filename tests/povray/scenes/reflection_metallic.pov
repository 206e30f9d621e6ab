// reflection_metallic: metals. Left: reflection { 0.7 metallic } on a gold pigment (the
// reflection is tinted by the pigment), with a finish-level `metallic` highlight (tinted
// too). Middle: the same reflection without metallic (untinted, a white highlight). Right:
// reflection { 0.2, 0.8 metallic 0.5 } on a copper pigment.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5.5> look_at <0, 0.6, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }
plane {
    y, 0
    pigment { checker color rgb 0.9 color rgb 0.3 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 4
    pigment { checker color rgb <0.2, 0.5, 0.9> color rgb <1, 1, 0.95> scale 0.6 }
    finish { ambient 0.4 diffuse 0.5 }
}
sphere {
    <-1.6, 0.65, 0>, 0.65
    pigment { color rgb <1, 0.75, 0.3> }
    finish { ambient 0.05 diffuse 0.3 specular 0.8 roughness 0.01 metallic
             reflection { 0.7 metallic } }
}
sphere {
    <0, 0.65, 0>, 0.65
    pigment { color rgb <1, 0.75, 0.3> }
    finish { ambient 0.05 diffuse 0.3 specular 0.8 roughness 0.01 reflection { 0.7 } }
}
sphere {
    <1.6, 0.65, 0>, 0.65
    pigment { color rgb <0.95, 0.5, 0.3> }
    finish { ambient 0.05 diffuse 0.3 phong 0.8 phong_size 60
             reflection { 0.2, 0.8 metallic 0.5 } }
}
