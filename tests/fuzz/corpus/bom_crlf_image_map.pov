sphere {
  0, 1
  pigment { image_map { png "a.png" filter all 0.5 transmit 2, 0.3 } }
}
