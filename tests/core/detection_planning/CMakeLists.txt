# Tests of core/detection_planning.
