%YAML:1.0
---
K_...:
   - "1"
   -Rot_1 "2"
K_1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1000., 0., 320., 0., 1000., 240., 0., 0., 1. ]
dist_1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0.1, -0.01, 0., 0., 0.001 ]
W_1: 640
H_1: 480
R_1: !!opencv-matrix
   rows: 4
   cols: 1
   dt: d
   :1.0
---
K_..data: [ 0., 0., 0. ]
Rot_1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T_1: !!o dat|: [ 1., 2. ]
