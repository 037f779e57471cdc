# Tests of core/object_segmentation.
