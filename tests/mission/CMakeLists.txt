# Tests of mission.
