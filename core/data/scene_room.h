// The surroundings of a scene's table (SceneRandomization::room): 1-3 walls (painted, tiled,
// wallpaper, wood panels) with kitchen cupboards (carcass, door panels with gaps, handles),
// counters, upper cupboards and shelves against them, a floor of many kinds (tiles, wood,
// carpet, concrete), and a table top other than wood (white laminate, speckled stone, cloth,
// dark glass). Default: no room, the plain generator's table and floor.
//
// Where things stand: everything of the room (walls, furniture) lies beyond the farthest point
// any camera of the scene can stand at (cameraReachM: horizontally, from the table centre), on
// the sides of the square |x|, |z| < reach; cameras and the table lie inside it, so no room
// surface can come between a camera and the table, cut the table or touch an object. World
// frame as core/data/scene_layout.h: table top at y = 0, floor at y = floorY.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/data/random.h"
#include "core/data/scene_camera.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

struct SceneLayout;

enum class WallFinish { Paint, Tiles, Wallpaper, WoodPanels };
enum class FloorFinish { Tiles, Wood, Carpet, Concrete };
enum class TableTopFinish { Wood, WhiteLaminate, Stone, Cloth, DarkGlass };
// Plain (paint / lacquer), wood grain, stone speckle, brushed metal (handles).
enum class BoxFinish { Plain, Wood, Stone, Metal };

// A patterned surface: colours A and B, the pattern's period (tile, plank, stripe width).
struct RoomFinish {
  Eigen::Vector3f colorA{0.8f, 0.8f, 0.8f}, colorB{0.6f, 0.6f, 0.6f};
  double periodM = 0.2;
};

struct RoomWall {
  int side = 0;            // 0: +x, 1: -x, 2: +z, 3: -z (the wall plane is that axis = +-distanceM)
  double distanceM = 2.0;  // from the table centre
  WallFinish finish = WallFinish::Paint;
  RoomFinish look;
};

// An axis-aligned box of furniture (cupboard carcass, door, handle, counter top, shelf board).
struct RoomBox {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  BoxFinish finish = BoxFinish::Plain;
  Eigen::Vector3f color{0.7f, 0.7f, 0.7f};
};

struct SceneRoom {
  bool enabled = false;
  double floorY = -0.75;
  double extentM = 4.0;  // the floor is [-extent, extent]^2, open sides end there
  std::vector<RoomWall> walls;
  std::vector<RoomBox> boxes;
  FloorFinish floor = FloorFinish::Concrete;
  RoomFinish floorLook;
  TableTopFinish tableTop = TableTopFinish::Wood;
  RoomFinish tableLook;       // the pattern over the table's own colours (not for Wood)
  float tableSpecular = 0.08f;  // the plain table's highlight weight
  std::uint64_t seed = 0;       // for the noise of the patterns
};

// A drawable part of the room: world-space mesh with normals, per-vertex albedo, highlight weight.
struct RoomSurface {
  TriangleMesh mesh;
  std::vector<Eigen::Vector3f> albedo;
  float specular = 0.0f;
};

// Walls, floor and furniture, gridded (cells of at most 4 cm on floors, 2.5 cm on walls and
// furniture) for per-vertex shading. Empty when the room is off.
std::vector<RoomSurface> roomSurfaces(const SceneRoom& room);

// The pattern of a non-wood table top at table point p (multiplies the table's albedo); ones
// for Wood or no room.
Eigen::Vector3f roomTableTopFactor(const SceneRoom& room, const Eigen::Vector3f& p);

// The largest horizontal distance from the table centre at which sampleSceneView can put the
// camera for a layout of this radius (distance range, lowest elevation, 4 sigma of look-at jitter).
double cameraReachM(double layoutRadiusM, const SceneCameraOptions& camera);

// A random room around `layout`'s table for cameras within `reachM` (cameraReachM): sets
// layout.room and, for a non-wood top, layout.table's colours. Draws only from `rng` (the scene's
// own room stream).
void sampleSceneRoom(SceneLayout& layout, double reachM, Rng& rng);

}  // namespace dtf
