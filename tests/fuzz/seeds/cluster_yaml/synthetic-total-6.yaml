# The 6-camera synthetic total-capture world ("gestures": 2 people waving, pointing,
# counting fingers, grasping, talking) on one machine (loopback DDS), with hands and faces:
# the edges bootstrap hand/face RoIs from the frame's own skeletons (parts: sync) and fusion
# fits SMPL-X bodies with them (fit: true, <out>/smpl/NNNNNN.json).
name: synthetic-total-6
fps: 25
frames: 200
rig:
  synthetic_total: {scenario: gestures, seed: 1}   # cameras: the scenario's 6
parts: sync                 # off | sync | pipelined
skeleton_deadline_ms: 40    # sync: wait at most this long for a frame's skeletons
fit: true
fusion:
  host: localhost
  deadline_ms: 40
  metrics: 127.0.0.1:9464
dds:
  domain: 0
  config: loopback
