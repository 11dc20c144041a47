# The Shelf benchmark replayed through the distributed runtime: one edge per camera
# (replaying that camera's recorded OpenPose detections) and the fusion node.
name: shelf-replay
fps: 25
frames: 301
rig:
  calibration: ../../../shared/data/shelf/calibration.json
cameras:
  - {id: "0", host: localhost, source: {replay: ../../../shared/data/shelf/detection}}
  - {id: "1", host: localhost, source: {replay: ../../../shared/data/shelf/detection}}
  - {id: "2", host: localhost, source: {replay: ../../../shared/data/shelf/detection}}
  - {id: "3", host: localhost, source: {replay: ../../../shared/data/shelf/detection}}
  - {id: "4", host: localhost, source: {replay: ../../../shared/data/shelf/detection}}
fusion:
  host: localhost
  deadline_ms: 40
  metrics: 127.0.0.1:9464
dds:
  domain: 0
  config: loopback
