// trace_level.pov: recursion depth, shown by two facing mirrors.
//
// Concept: a recursive ray tracer must stop somewhere. Between two parallel mirrors every
// reflected ray hits the other mirror and spawns another, forever; max_trace_level cuts the
// ray tree off. A ray that would go deeper than the limit returns black (in POV-Ray and in
// snell), so the corridor of reflections ends in a black hole whose depth is the limit.
//
// Level below counts reflections. POV-Ray's max_trace_level counts the camera ray as level 1,
// so the scene sets max_trace_level to Level + 1:
//   Level 0: the mirrors are black (only camera rays; no reflected ray is traced)
//   Level 1: each mirror shows the room once, the other mirror in it is black
//   Level 2: one more image inside that one, and so on.
// Each mirror is slightly green and reflects 90%, so every bounce is darker and greener.
//
// Render:  snell render examples/trace_level.pov --declare Level=0 -o level0.png
//          snell render examples/trace_level.pov --declare Level=1 -o level1.png
//          snell render examples/trace_level.pov --declare Level=2 -o level2.png
//          snell render examples/trace_level.pov --declare Level=12 -o level12.png
//          povray +Iexamples/trace_level.pov Declare=Level=2

#version 3.7;

#ifndef (Level)
    #declare Level = 2;
#end

global_settings {
    assumed_gamma 1.0
    max_trace_level Level + 1
}

camera {
    location <-0.9, 1.9, -1.2>
    look_at  <1.0, 1.35, 0.6>
    angle 70
}

light_source { <0, 3.8, -0.5> color rgb 1 }
light_source { <0, 2.5, 3> color rgb 0.3 }

background { color rgb <0.5, 0.7, 1.0> }

// Floor and back wall of the "room" between the mirrors.
plane {
    y, 0
    pigment { checker color rgb 0.85 color rgb 0.25 scale 0.5 }
    finish { ambient 0.15 diffuse 0.7 }
}
plane {
    z, 4
    pigment { color rgb <0.9, 0.8, 0.6> }
    finish { ambient 0.15 diffuse 0.7 }
}

// The two mirrors, facing each other across x = -2 .. 2.
#declare MirrorFinish = finish { ambient 0 diffuse 0 reflection 0.9 }
box {
    <-2.1, 0.3, -1.5>, <-2.0, 3.2, 3.0>
    pigment { color rgb <0.8, 1.0, 0.85> }
    finish { MirrorFinish }
}
box {
    <2.0, 0.3, -1.5>, <2.1, 3.2, 3.0>
    pigment { color rgb <0.8, 1.0, 0.85> }
    finish { MirrorFinish }
}

// Something between them to be reflected: a red ball on a white pillar.
cylinder {
    <0.6, 0, 1.2>, <0.6, 0.9, 1.2>, 0.15
    pigment { color rgb 0.9 }
}
sphere {
    <0.6, 1.2, 1.2>, 0.3
    pigment { color rgb <0.9, 0.15, 0.1> }
    finish { phong 0.8 phong_size 60 }
}
