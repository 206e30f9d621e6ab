// transparent_shadows.pov: shadows of transparent objects, filter against transmit.
//
// Concept: a shadow ray asks "does light reach this point?". When it meets a transparent
// occluder it does not stop: the light is attenuated by the occluder's pigment and the ray
// goes on to the next occluder (and several occluders multiply). A shadow ray is not
// refracted, so there are no caustics; the glass only dims and tints.
//   filter F:   lets through F of the light, tinted by the pigment colour (coloured glass):
//               the shadow is coloured.
//   transmit T: lets through T of the light unchanged (a thin veil): the shadow is grey.
// Left: red, green and blue panes, one behind the other, with filter 0.8, cast red, green and
// blue shadows; where two shadows overlap the light has passed both filters, and the product
// of two different colours is nearly black (red glass stops green light). Right: the same
// panes with transmit 0.8 cast grey shadows, darker where two overlap (0.8 x 0.8). Front: a
// clear glass ball (filter 0.9, ior 1.5) casts a pale shadow with no bright caustic spot, and
// a ball that transmits half of the light casts a half shadow.
//
// Render:  snell render examples/transparent_shadows.pov -o transparent_shadows.png
//          povray +Iexamples/transparent_shadows.pov

#version 3.7;

global_settings { assumed_gamma 1.0 }

camera {
    location <0, 4.6, -7.0>
    look_at  <0, 0.4, 0.3>
    angle 52
}

// One light behind the panes, so their shadows fall towards the camera.
light_source { <0, 5, 8> color rgb 1 }

background { color rgb <0.2, 0.22, 0.25> }

plane {
    y, 0
    pigment { color rgb 0.9 }
    finish { ambient 0.15 diffuse 0.8 }
}

#declare Pane = box { <-0.5, 0, -0.04>, <0.5, 1.4, 0.04> }
#declare PaneFinish = finish { ambient 0.05 diffuse 0.2 phong 0.5 phong_size 80 }

// Filtering panes: the shadows take the pane's colour.
object { Pane translate <-2.1, 0, 2.6>
         pigment { color rgbf <1, 0.1, 0.1, 0.8> } finish { PaneFinish } }
object { Pane translate <-1.9, 0, 1.5>
         pigment { color rgbf <0.1, 1, 0.1, 0.8> } finish { PaneFinish } }
object { Pane translate <-1.7, 0, 0.4>
         pigment { color rgbf <0.15, 0.3, 1, 0.8> } finish { PaneFinish } }

// Transmitting panes: the same colours, but the light passes untinted: grey shadows.
object { Pane translate <2.1, 0, 2.6>
         pigment { color rgbt <1, 0.1, 0.1, 0.8> } finish { PaneFinish } }
object { Pane translate <2.3, 0, 1.5>
         pigment { color rgbt <0.1, 1, 0.1, 0.8> } finish { PaneFinish } }
object { Pane translate <2.5, 0, 0.4>
         pigment { color rgbt <0.15, 0.3, 1, 0.8> } finish { PaneFinish } }

// A clear glass ball: a pale, caustic-free shadow.
sphere {
    <-0.75, 0.5, -0.6>, 0.5
    pigment { color rgbf <1, 1, 1, 0.9> }
    finish { ambient 0 diffuse 0 specular 0.8 roughness 0.002 reflection { 0, 1 fresnel on } }
    interior { ior 1.5 }
}

// A ball that lets half of the light through unchanged: a half shadow.
sphere {
    <0.75, 0.5, -0.6>, 0.5
    pigment { color rgbt <0.95, 0.75, 0.2, 0.5> }
    finish { ambient 0.1 diffuse 0.6 phong 0.6 phong_size 60 }
}
