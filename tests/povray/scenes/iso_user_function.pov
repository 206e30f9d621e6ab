// iso_user_function: user functions with parameters calling each other (inlined), select,
// pow and trig, a threshold, inverse in a CSG difference with a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, -0.2, 0> angle 40 }
light_source { <-4, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.25, 0.3> }
#declare Blend = function(a, b, k) { min(a, b) - pow(max(k - abs(a - b), 0), 2) / (4 * k) }
#declare Ball = function(px, py, pz, r) { sqrt(px * px + py * py + pz * pz) - r }
#declare Shape = function {
    Blend(Ball(x - 0.5, y, z, 0.6), Ball(x + 0.5, y, z, 0.6), 0.4)
        + select(y, 0, 0.15 * y * cos(6 * x) * cos(6 * z))
}
difference {
    isosurface {
        function { Shape(x, y, z) }
        contained_by { box { <-1.4, -0.8, -0.9>, <1.4, 0.8, 0.9> } }
        threshold 0.02
        max_gradient 2
        accuracy 0.0001
        pigment { color rgb <0.8, 0.75, 0.3> }
        finish { ambient 0.1 diffuse 0.7 phong 0.3 }
    }
    sphere { <0, 0.6, -0.5>, 0.45 pigment { color rgb <0.9, 0.2, 0.2> } }
    rotate y * 15
}
