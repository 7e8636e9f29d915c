# The lab's objects for the robot bridge (flatslide/object_catalogue.h): one
# tag36h11 AprilTag on each object's top, and the table's own tags. Sizes in
# metres, as the simulator's shapes (shape names: docs/config.md, "Scene
# files"). An example set; measure and list your own objects.
table_tags:                  # tags fixed at table height, square to its axes (top edge toward +y); at least 4
  # x, y: the centre, table frame (m); size: side of the black square (m; 0 or absent: the centre alone is fitted)
  - {id: 0, x: -0.23, y: -0.19, size: 0.05}
  - {id: 1, x: 0.23, y: -0.19, size: 0.05}
  - {id: 2, x: 0.23, y: 0.19, size: 0.05}
  - {id: 3, x: -0.23, y: 0.19, size: 0.05}
  # two more on the sides objects are not slid past: an object overhanging a corner may hide a corner tag
  - {id: 4, x: -0.23, y: 0.0, size: 0.05}
  - {id: 5, x: 0.0, y: -0.19, size: 0.05}
objects:                     # tag_size: side of the tag's black square (m, default 0.03), printed with a one-cell white margin
  - {tag: 10, name: "blue book", shape: rectangle, size_a: 0.08, size_b: 0.06, thickness: 0.015, target: true}
  - {tag: 11, name: "grey board", shape: rectangle, size_a: 0.07, size_b: 0.05, thickness: 0.012}
  - {tag: 12, name: "white plate", shape: disc, size_a: 0.07, size_b: 0.07, thickness: 0.012, target: true}
  - {tag: 13, name: "wooden triangle", shape: triangle_equilateral, size_a: 0.07, size_b: 0.07, thickness: 0.015,
     tag_size: 0.02}
  - {tag: 14, name: "coaster", shape: hexagon, size_a: 0.06, size_b: 0.06, thickness: 0.01,
     tag_in_body: {x: 0.0, y: 0.0, yaw: 0.0}, tag_size: 0.025}
