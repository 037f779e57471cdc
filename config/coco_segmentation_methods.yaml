# Pipeline B (docs/architecture.md, Pipeline B): which segmentation method each detector class
# gets. Keys are the 80 COCO class names exactly as the detector's names file
# spells them (data/detector/yolo-fastest-1.1/coco.names); values are one of
#   planar                  the dominant plane (signs, books, boards)
#   vertical_planar_handle  a vertical plane and the handle in front of it
#                           (doors, fridges, ovens, monitors, laptop screens)
#   horizontal_planar       the dominant horizontal plane (tables, beds, trays)
#   tabletop                everything above the support plane (small or
#                           irregular things standing on a table or the floor)
#   cylinder                a RANSAC cylinder (bottles, cups, cans, vases)
#   sphere                  a RANSAC sphere (balls, fruit)
#   region_growing          the largest smooth region (animals, people, bags)
#   none                    the labelled cloud as it is
# This file is compiled into graspd (ClassMethodTable::BuiltIn); a file of the
# same layout given at run time replaces it, and single classes can be
# overridden per config or request.
default: region_growing
classes:
  person: region_growing
  bicycle: region_growing
  car: region_growing
  motorbike: region_growing
  aeroplane: region_growing
  bus: region_growing
  train: region_growing
  truck: region_growing
  boat: region_growing
  traffic light: region_growing
  fire hydrant: cylinder
  stop sign: planar
  parking meter: region_growing
  bench: horizontal_planar
  bird: region_growing
  cat: region_growing
  dog: region_growing
  horse: region_growing
  sheep: region_growing
  cow: region_growing
  elephant: region_growing
  bear: region_growing
  zebra: region_growing
  giraffe: region_growing
  backpack: region_growing
  umbrella: region_growing
  handbag: region_growing
  tie: region_growing
  suitcase: tabletop
  frisbee: planar
  skis: planar
  snowboard: planar
  sports ball: sphere
  kite: planar
  baseball bat: cylinder
  baseball glove: region_growing
  skateboard: horizontal_planar
  surfboard: planar
  tennis racket: planar
  bottle: cylinder
  wine glass: cylinder
  cup: cylinder
  fork: tabletop
  knife: tabletop
  spoon: tabletop
  bowl: tabletop
  banana: tabletop
  apple: sphere
  sandwich: tabletop
  orange: sphere
  broccoli: tabletop
  carrot: tabletop
  hot dog: tabletop
  pizza: horizontal_planar
  donut: tabletop
  cake: tabletop
  chair: region_growing
  sofa: region_growing
  pottedplant: region_growing
  bed: horizontal_planar
  diningtable: horizontal_planar
  toilet: region_growing
  tvmonitor: vertical_planar_handle
  laptop: vertical_planar_handle
  mouse: tabletop
  remote: tabletop
  keyboard: horizontal_planar
  cell phone: tabletop
  microwave: vertical_planar_handle
  oven: vertical_planar_handle
  toaster: tabletop
  sink: horizontal_planar
  refrigerator: vertical_planar_handle
  book: planar
  clock: planar
  vase: cylinder
  scissors: tabletop
  teddy bear: region_growing
  hair drier: region_growing
  toothbrush: tabletop
