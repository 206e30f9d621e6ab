// horizon.pov: a checkerboard plane reaching to the horizon.
//
// Concept: aliasing and texture filtering. Each pixel covers a patch of the plane that grows
// with distance, and faster the more grazing the view. Near the camera a pixel sees part of
// one check; towards the horizon it covers many checks, and a single point sample per pixel
// picks one of them at random, so the far checks turn into moire patterns and noise instead
// of the grey they average to. Supersampling (more rays per pixel) reduces the error slowly;
// filtering the checker over each pixel's footprint (from ray differentials, or from the ray
// distance for a plane seen directly like this one) removes it at the cost of one sample.
// A mirror ball shows the same floor through a curved reflection, where the footprint grows
// even faster.
//
// Render:  snell render examples/horizon.pov -o horizon.png
//          snell render examples/horizon.pov --texture-filter none -o horizon-aliased.png
//          snell converge examples/horizon.pov -o horizon-converge/
//          povray +Iexamples/horizon.pov

#version 3.7;

global_settings { assumed_gamma 1.0 }

camera {
    location <0, 1.0, -4>
    look_at  <0, 0, 8>
    angle 60
}

light_source { <-10, 20, -10> color rgb 1 }

background { color rgb <0.55, 0.7, 0.95> }

plane {
    y, 0
    pigment { checker color rgb <0.95, 0.95, 0.9> color rgb <0.12, 0.15, 0.3> }
    finish { ambient 0.2 diffuse 0.8 }
}

sphere {
    <1.5, 0.6, 1.2>, 0.6
    pigment { color rgb 0.9 }
    finish { ambient 0 diffuse 0.05 reflection 0.85 phong 0.8 phong_size 200 }
}
