# graspctl batch manifest over the real clouds of the shared data folder
# (../shared/data, README there), plus one RGB-D frame. Format: docs/batch.md.
#   graspctl --server localhost:50051 batch --manifest deploy/batch/real_clouds.yaml \
#       --data-dir ../shared/data --out out/batch
# ${GRASPD_DATA_DIR} is --data-dir, else $GRASPD_DATA_DIR, else $GRASP_DATA_DIR (no default).
defaults:
  planner: box
  max_grasps: 8
scenes:
  - id: gpd_table_mug               # 104k points, ASCII XYZ, a mug on a table
    cloud: ${GRASPD_DATA_DIR}/clouds/gpd/table_mug.pcd
  - id: gpd_krylon                  # a spray can, 4.5k points
    cloud: ${GRASPD_DATA_DIR}/clouds/gpd/krylon.pcd
  - id: pcl_table_scene_mug         # organized 640x480 stereo, binary_compressed
    cloud: ${GRASPD_DATA_DIR}/clouds/pcl/table_scene_mug_stereo_textured.pcd
  - id: pcl_milk
    cloud: ${GRASPD_DATA_DIR}/clouds/pcl/milk.pcd
  - id: pcl_milk_color
    cloud: ${GRASPD_DATA_DIR}/clouds/pcl/milk_color.pcd
  - id: pcl_grabber_142255
    cloud: ${GRASPD_DATA_DIR}/clouds/pcl/grabber_sequences/frame_20121214T142255.814212.pcd
  - id: pcl_grabber_142256a
    cloud: ${GRASPD_DATA_DIR}/clouds/pcl/grabber_sequences/frame_20121214T142256.068683.pcd
  - id: pcl_grabber_142256b
    cloud: ${GRASPD_DATA_DIR}/clouds/pcl/grabber_sequences/frame_20121214T142256.332395.pcd
  - id: pcl_rs1_antipodal           # 290k points, unorganized; antipodal grasps
    cloud: ${GRASPD_DATA_DIR}/clouds/pcl/alignment_prerejective/rs1.pcd
    planner: antipodal
    max_grasps: 4
  - id: tum_desk_rgbd               # RGB-D frame, depth / 5000 = metres
    depth: ${GRASPD_DATA_DIR}/rgbd/open3d/TUM_depth.png
    color: ${GRASPD_DATA_DIR}/rgbd/open3d/TUM_color.png
    intrinsics: ${GRASPD_DATA_DIR}/rgbd/open3d/camera_primesense.json
    depth_scale: 0.0002
