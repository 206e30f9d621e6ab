// refraction.pov: Snell's law, n1 sin(theta1) = n2 sin(theta2), and total internal reflection.
//
// Concept: a ray entering a denser medium bends towards the normal, and away from it on the
// way out. Three demonstrations, left to right:
//   - The broken stick: a red rod dipped into a tank of water (ior 1.33) seems to bend at the
//     surface, because the part under water is seen along refracted rays.
//   - A glass ball (ior 1.5) acts as a strong lens: the checkered wall behind it is seen
//     upside down and reversed.
//   - A right-angle glass prism: rays entering its front face meet the long (diagonal) face
//     inside at 45 degrees, above the critical angle asin(1/1.5) = 41.8 degrees, and are
//     totally reflected: the front face shows the green ball standing to the right of the
//     prism, as a periscope does, although no mirror coating is anywhere.
// Refraction needs two things in POV-Ray and in snell: a pigment that lets light through
// (filter or transmit) and an interior with an ior.
//
// Render:  snell render examples/refraction.pov -o refraction.png
//          povray +Iexamples/refraction.pov

#version 3.7;

global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera {
    location <0, 2.4, -7>
    look_at  <0, 0.8, 0>
    angle 50
}

light_source { <-3, 8, -6> color rgb 1 }
light_source { <5, 5, -4> color rgb 0.4 }

background { color rgb <0.7, 0.8, 0.95> }

plane {
    y, 0
    pigment { checker color rgb 0.85 color rgb 0.55 scale 0.5 }
    finish { ambient 0.15 diffuse 0.75 }
}
plane {
    z, 2.5
    pigment { checker color rgb <0.2, 0.3, 0.7> color rgb <0.95, 0.95, 0.9> scale 0.7 }
    finish { ambient 0.25 diffuse 0.6 }
}

#declare GlassFinish = finish {
    ambient 0 diffuse 0
    specular 0.8 roughness 0.002
    reflection { 0, 1 fresnel on }
    conserve_energy
}

// ---- The broken stick ------------------------------------------------------------------
// A block of water (a real tank would add thin glass walls; the water alone shows the
// effect).
box {
    <-3.1, 0.001, -0.6>, <-1.4, 1.1, 0.6>
    pigment { color rgbf <0.85, 0.95, 1.0, 0.95> }
    finish { GlassFinish }
    interior { ior 1.33 }
}
cylinder {
    <-2.8, 0.1, 0.4>, <-1.6, 2.1, -0.7>, 0.06
    pigment { color rgb <0.9, 0.15, 0.1> }
    finish { phong 0.5 phong_size 40 }
}

// ---- The glass ball lens ---------------------------------------------------------------
sphere {
    <0, 0.8, 0>, 0.8
    pigment { color rgbf <1, 1, 1, 0.97> }
    finish { GlassFinish }
    interior { ior 1.5 }
}

// ---- The totally reflecting prism ------------------------------------------------------
// A unit square cut along its diagonal: legs facing the camera (-z) and the right (+x).
intersection {
    box { <-0.5, 0, -0.5>, <0.5, 1.2, 0.5> }
    plane { <-1, 0, 1>, 0 }
    pigment { color rgbf <1, 1, 1, 0.97> }
    finish { GlassFinish }
    interior { ior 1.5 }
    translate <1.6, 0.001, -0.4>
}
sphere {
    <2.85, 0.4, -0.4>, 0.4
    pigment { color rgb <0.1, 0.8, 0.2> }
    finish { phong 0.6 phong_size 60 }
}
