#ifndef OMPL_IP_VIZ_SVG_WRITER_
#define OMPL_IP_VIZ_SVG_WRITER_

#include "ompl_ip/geodesic/GeodesicField.h"
#include "ompl_ip/geometry/Scene.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace ompl_ip
{
    /** \brief One more path in a picture that compares planners: drawn in its own colour and named in the legend. */
    struct SvgComparedPath
    {
        /** \brief The legend's text for it (e.g. "InteriorPoint, 0.15 s, length 4.05"). */
        std::string label;

        /** \brief Its colour, an SVG colour ("#1f77b4"). */
        std::string colour;

        /** \brief The robot's origin poses along the path, in order (at least two to be drawn). */
        std::vector<Eigen::Isometry3d> poses;
    };

    /** \brief What to draw in an SVG picture of a scene and a motion.

        Poses are 3D isometries (world from body) of the robot's origin; planar ones lie in z = 0 and turn about
        z. A planar scene is drawn in one panel, x to the right and y up; a spatial scene in two panels side by
        side with the same scale, the top view (x right, y up) and the side view (x right, z up). Every sphere is
        a circle of its true radius at its projected centre, every box the convex hull of its projected corners. */
    struct SvgDrawing
    {
        /** \brief The scene: workspace bounds, obstacles and robot (required). */
        ScenePtr scene;

        /** \brief The robot's origin poses along the path, in order (may be empty). The origin is drawn as a
            polyline through all of them and the robot as a motion trace (see traceCount). */
        std::vector<Eigen::Isometry3d> path;

        /** \brief Further paths to compare with (e.g. one per planner): each the polyline of its origin in its
            colour, with the robot's outline at comparedTraceCount poses along it (spaced as the trace), and a legend
            entry of its label. Drawn above the field and the obstacles, below the main path's trace. */
        std::vector<SvgComparedPath> comparedPaths;

        /** \brief How many robot outlines each compared path shows (0: none). */
        unsigned int comparedTraceCount{5};

        /** \brief The start pose, drawn highlighted in blue (the paper's "strong blue"). */
        std::optional<Eigen::Isometry3d> start;

        /** \brief The goal pose, drawn highlighted in green. */
        std::optional<Eigen::Isometry3d> goal;

        /** \brief Extra goals: each is marked by a small green cross at the end effector's position. */
        std::vector<Eigen::Isometry3d> goalSet;

        /** \brief A line of text on top of the picture (planner, status, length...); empty for none. */
        std::string title;

        /** \brief How many robot poses the motion trace shows: poses evenly spaced along the path, by the arc
            length of the keypoints' motion (origin translation plus lever arm times rotation angle), the first
            and last included, interpolated between path poses as OMPL interpolates SE(2)/SE(3) (linear position,
            shortest rotation). A path of one pose shows that pose once; an empty path or 0 shows none. Colour
            goes from purple (early) to orange (late) and opacity grows from faint to strong. */
        unsigned int traceCount{20};

        /** \brief An optional underlay: the geodesic distance field as a faint colour map (the colours of
            renderFieldSvg(), one square per grid node, see fieldCellsSvg()) below the obstacles; in 3D the slices
            through the field's goal (z = goal z in the top view, y = goal y in the side view). Null: none. Its
            dimension must be the scene's. */
        GeodesicFieldPtr field;
    };

    /** \brief The SVG document (UTF-8 text, starting with "<svg" and ending with "</svg>\n") that draws
        \e drawing: the workspace (the bounds of the robot's origin, dashed, widened by the robot's bounding radius
        so that the robot fits) with a grid and labelled axis ticks as its scale, the obstacles as filled polygons,
        the path of the origin as a polyline, the robot (one circle per keypoint, a thin line joining consecutive
        keypoints) at the traced poses, at the start and at the goal, the end effector marked at start and goal,
        the goal-set markers, the title and a legend; with a field, its colour map below everything but the
        workspace's background and grid (`<rect class="field-cell">`). Throws ompl_ip::Exception without a scene or on a
        non-finite pose or a field of another dimension. */
    std::string renderSvg(const SvgDrawing &drawing);

    /** \brief Write renderSvg(\e drawing) to \e file atomically: the document goes to a temporary file in the
        same directory, which is then renamed over \e file, so that a failure leaves neither a partial \e file
        nor the temporary behind (an existing \e file is kept unchanged). Throws ompl_ip::InputError naming the
        file when it cannot be written. */
    void writeSvg(const std::string &file, const SvgDrawing &drawing);
}  // namespace ompl_ip

#endif
