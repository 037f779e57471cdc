# Model card of GR-ConvNet (16 channels, RGB-D, Cornell image-wise split),
# exported to ONNX opset 11 from the authors' published checkpoint; the model
# itself lives in the shared data (../shared/data/models/grconvnet3_cornell_rgbd_ch16,
# BSD-3-Clause, see its LICENSE). Read by core/generative/model_card.h.
name: grconvnet3_cornell_rgbd_ch16
model_file: model.onnx            # relative to the model directory
input:
  name: input
  width: 224                      # trained on 224x224 crops
  height: 224
  channels: [depth, red, green, blue]
  any_size: true                  # fully convolutional: whole-image mode runs the image as is
  size_multiple: 8
normalisation:
  depth_clip_m: 1.0               # depth in metres minus the input's mean, clipped to ±1
  colour_scale: 255.0             # colour / 255 minus the input's mean over all planes
outputs:
  quality: pos
  cos2theta: cos
  sin2theta: sin
  width: width
  width_scale_px: 150.0           # width × 150 = opening in input pixels
  angle_convention: image_y_up    # Cornell labels: angle counter-clockwise on screen
postprocess:
  quality_sigma_px: 2.0
  angle_sigma_px: 2.0
  width_sigma_px: 1.0
  peak_min_distance_px: 20
  peak_threshold: 0.2
  jaw_length_ratio: 0.5           # jaw length = opening / 2, as the authors draw grasps
