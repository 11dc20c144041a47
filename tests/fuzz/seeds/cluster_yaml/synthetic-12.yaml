# A 12-camera synthetic rig with 6 people on one machine (loopback DDS).
name: synthetic-12
fps: 30
frames: 300
rig:
  synthetic: {cameras: 12, people: 6, seed: 3}
fusion:
  host: localhost
  deadline_ms: 30
  metrics: 127.0.0.1:9464
dds:
  domain: 0
  config: loopback
