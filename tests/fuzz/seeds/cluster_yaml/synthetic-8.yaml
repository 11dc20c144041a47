# An 8-camera synthetic rig with 4 people (the embedded default: nothing to bring). Two
# hosts: four edges on each, fusion on the first; DDS over unicast to both.
name: synthetic-8
fps: 30
frames: 300
rig:
  synthetic: {cameras: 8, people: 4, seed: 1}
cameras:
  - {id: "0", host: capture-a, source: {synthetic: true}}
  - {id: "1", host: capture-a, source: {synthetic: true}}
  - {id: "2", host: capture-a, source: {synthetic: true}}
  - {id: "3", host: capture-a, source: {synthetic: true}}
  - {id: "4", host: capture-b, source: {synthetic: true}}
  - {id: "5", host: capture-b, source: {synthetic: true}}
  - {id: "6", host: capture-b, source: {synthetic: true}}
  - {id: "7", host: capture-b, source: {synthetic: true}}
fusion:
  host: capture-a
  deadline_ms: 30
  metrics: 127.0.0.1:9464
dds:
  domain: 0
  config: lan-unicast
  peers: [capture-a, capture-b]
