// An animation for the command-line tests: a sphere that moves with the clock, its colour
// from frame_number; #debug prints every animation identifier. Declare FailAt=N makes frame N
// fail with #error.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (FailAt) #declare FailAt = -1; #end
#if (frame_number = FailAt) #error "frame failed on purpose" #end
#debug concat("clock=", str(clock, 0, 4), " delta=", str(clock_delta, 0, 4), " on=",
              str(clock_on, 0, 0), " frame=", str(frame_number, 0, 0), " first=",
              str(initial_frame, 0, 0), " last=", str(final_frame, 0, 0), " from=",
              str(initial_clock, 0, 2), " to=", str(final_clock, 0, 2), "\n")
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> angle 40 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <-1 + 2 * clock, 0.7, 0>, 0.7
    pigment { color rgb <0.9, 0.1 * frame_number, 0.2> } finish { phong 0.5 } }
