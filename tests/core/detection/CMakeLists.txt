# Tests of core/detection.
