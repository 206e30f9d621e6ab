// whitted.pov: the classic Whitted ray-tracing scene (after Turner Whitted, 1980).
//
// Concept: recursive ray tracing. Every camera ray that hits a surface spawns
//   - one shadow ray per light (is the light visible from here?),
//   - a reflected ray, if the finish reflects (the mirror sphere),
//   - a refracted ray, if the pigment lets light through and the interior has an ior
//     (the glass sphere: the ray bends by Snell's law on the way in and again on the way out),
// and each of those rays is traced the same way, until max_trace_level is reached. The glass
// sphere's reflection follows Fresnel's law: weak when seen face-on, strong at its rim.
// The two lights give two shadows per object; the glass sphere's shadows are pale because
// shadow rays pass through filtering surfaces (they are not refracted: no caustics).
//
// Render:  snell render examples/whitted.pov -o whitted.png -w 640 -h 480 --aa adaptive
//          povray +Iexamples/whitted.pov +W640 +H480 +A0.3   (POV-Ray 3.7 renders it too)
//          snell trace-pixel examples/whitted.pov 100 70 -w 160 -h 120   (one pixel's ray tree)

#version 3.7;

// The recursion depth; `--declare Level=1/2/3` shows the tree cut short (trace-pixel).
#ifndef (Level) #declare Level = 10; #end

global_settings {
    assumed_gamma 1.0
    max_trace_level Level
}

camera {
    location <0.3, 1.9, -6.2>
    look_at  <0.0, 0.85, 0.0>
    angle 46
}

// Key light high on the left, a dimmer fill light on the right.
light_source { <-6, 9, -5> color rgb <1.0, 0.96, 0.9> }
light_source { < 7, 5, -6> color rgb <0.35, 0.4, 0.5> }

background { color rgb <0.38, 0.58, 0.92> }

// Whitted's red and yellow checkerboard floor, reaching to the horizon.
plane {
    y, 0
    pigment { checker color rgb <0.85, 0.12, 0.06> color rgb <0.95, 0.82, 0.18> }
    finish { ambient 0.12 diffuse 0.8 }
}

// The mirror sphere, behind: almost all of what it shows is reflected.
sphere {
    <-1.15, 1.1, 1.6>, 1.1
    pigment { color rgb <0.85, 0.88, 0.9> }
    finish {
        ambient 0 diffuse 0.05
        phong 0.9 phong_size 300
        reflection 0.85
    }
}

// The glass sphere, in front: clear, refracting, with Fresnel reflection.
sphere {
    <1.0, 0.8, -0.45>, 0.8
    pigment { color rgbf <0.96, 0.98, 1.0, 0.92> }
    finish {
        ambient 0 diffuse 0
        specular 0.9 roughness 0.001
        reflection { 0.0, 1.0 fresnel on }
        conserve_energy
    }
    interior { ior 1.5 }
}

// A small opaque ball behind the glass, so the refraction has something to bend.
sphere {
    <2.1, 0.35, 1.6>, 0.35
    pigment { color rgb <0.1, 0.45, 0.25> }
    finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 80 }
}
