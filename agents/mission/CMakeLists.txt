# Mission config and the protobuf text-format loader: owned by the mission work.
