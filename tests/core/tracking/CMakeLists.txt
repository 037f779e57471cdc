# Tests of core/tracking.
