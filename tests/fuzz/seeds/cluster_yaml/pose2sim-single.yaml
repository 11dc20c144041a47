# Real footage as a cluster: the four phones of examples/pose2sim-single, one edge per
# camera (MoveNet bodies, palm detector, hand landmarks, dlib faces) and fusion fitting
# SMPL-X bodies, over Cyclone DDS on this machine. Video sources make the rig recorded:
# fusion takes every frame whole and the edges advance on its acknowledgements, however
# slow detection is, so the run equals `tcap process` on the same videos.
name: pose2sim-single
fps: 60
rig:
  calibration: ../../examples/pose2sim-single/Calib.qca.txt
parts: pipelined
fit: true
detectors: {body: 256, hand: full, palm: true, models: ../../build/models}
cameras:
  - {id: cam01, source: {video: ../../examples/pose2sim-single/videos/cam01.mp4}}
  - {id: cam02, source: {video: ../../examples/pose2sim-single/videos/cam02.mp4}}
  - {id: cam03, source: {video: ../../examples/pose2sim-single/videos/cam03.mp4}}
  - {id: cam04, source: {video: ../../examples/pose2sim-single/videos/cam04.mp4}}
fusion:
  host: localhost
  metrics: ""
dds:
  domain: 0
  config: loopback
