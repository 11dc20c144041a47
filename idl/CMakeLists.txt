# idl/: DDS wire types (Cyclone idlc) and the protobuf schemas of recordings.
# The distributed runtime (issue 3) fills this folder; nothing is built from it yet.
