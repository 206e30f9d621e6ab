// magnifier.pov: a magnifying glass over a fine checkerboard and a picture.
//
// Concept: texture filtering and ray differentials. Under the lens, the checks and the
// picture are magnified: a pixel's footprint on the floor, seen through the lens, is much
// smaller than the footprint of a pixel that sees the floor directly. Away from the lens,
// towards the back, the fine checks get smaller than a pixel and alias into moire. A texture
// filter must therefore follow the rays: filtering by ray length alone ("distance") blurs
// the magnified checks as if they were far away, while ray differentials, carried through
// both refractions of the lens, give the right footprint everywhere.
//
// The lens is the intersection of two spheres of radius 2 whose centres are 3.6 apart: a
// biconvex lens 0.4 thick and 1.74 wide, focal length about 2 (lensmaker's equation,
// ior 1.5). Held 1.1 above the floor, inside its focal length, it shows an upright image
// magnified two to three times.
// The picture is snell_card.png (made by make_snell_card.py), mapped onto a thin box with
// image_map.
//
// Render:  snell render examples/magnifier.pov -o magnifier.png
//          snell render examples/magnifier.pov --texture-filter none -o magnifier-none.png
//          cd examples && povray +Imagnifier.pov +W640 +H480
//          (POV-Ray looks for the PNG in the current folder and its library path, not in the
//          scene's folder: render from examples/ or add +Lexamples.)

#version 3.7;

global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera {
    location <0.2, 4.6, -2.6>
    look_at  <-0.3, 0.3, 0.4>
    angle 55
}

light_source { <-4, 9, -4> color rgb 1 }
light_source { <5, 6, -2> color rgb 0.3 }

background { color rgb <0.7, 0.78, 0.9> }

// A fine checkerboard: 0.1 units per check.
plane {
    y, 0
    pigment { checker color rgb 0.95 color rgb 0.1 scale 0.1 }
    finish { ambient 0.15 diffuse 0.75 }
}

// The picture: a 2 x 2 card lying on the floor, the image's top edge away from the camera.
box {
    <0, 0, 0>, <1, 0.005, 1>
    pigment {
        image_map { png "snell_card.png" interpolate 2 }
        rotate 90 * x
    }
    finish { ambient 0.15 diffuse 0.75 }
    scale <2, 1, 2>
    translate <-2.2, 0, -0.4>
}

// The magnifying glass: lens, metal rim and handle.
// The lens is tilted towards the camera, so the camera looks through it along its axis.
#declare LensCentre = <-0.25, 1.1, -0.45>;
#declare LensTilt = -35 * x;
intersection {
    sphere { <0, -1.8, 0>, 2 }
    sphere { <0, 1.8, 0>, 2 }
    pigment { color rgbf <1, 1, 1, 0.98> }
    finish {
        ambient 0 diffuse 0
        specular 0.8 roughness 0.002
        reflection { 0, 1 fresnel on }
        conserve_energy
    }
    interior { ior 1.5 }
    rotate LensTilt
    translate LensCentre
}
union {
    torus { 0.89, 0.05 }
    cylinder { <0.92, 0, 0>, <2.2, 0, -0.9>, 0.06 }
    pigment { color rgb <0.75, 0.6, 0.3> }
    finish { ambient 0.1 diffuse 0.5 specular 0.6 roughness 0.02 reflection 0.3 metallic }
    rotate LensTilt
    translate LensCentre
}
