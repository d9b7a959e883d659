#ifndef OMPL_IP_ROBOT_KEYPOINT_ROBOT_
#define OMPL_IP_ROBOT_KEYPOINT_ROBOT_

#include <Eigen/Core>

#include <vector>

namespace ompl_ip
{
    /** \brief A sphere attached to the robot's body: the unit of collision geometry the optimizer sees. */
    struct Keypoint
    {
        /** \brief Centre in the body frame (z = 0 for planar robots). */
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};

        /** \brief Radius (> 0). */
        double radius{0.05};
    };

    /** \brief A free-flying rigid body represented by keypoint spheres in its body frame, one of which is the
        end effector that goal constraints refer to (as in the paper, about ten keypoints). */
    class KeypointRobot
    {
    public:
        /** \brief A robot of dimension 2 (planar, SE(2)) or 3 (spatial, SE(3)) with the given keypoints. */
        KeypointRobot(unsigned int dimension, std::vector<Keypoint> keypoints, unsigned int endEffector = 0);

        /** \brief A straight bar along the body x axis: \e count spheres of diameter \e thickness whose union
            spans \e length, centred on the origin; the end effector is the middle sphere. */
        static KeypointRobot bar(unsigned int dimension, double length, double thickness, unsigned int count);

        /** \brief 2 for planar robots, 3 for spatial ones. */
        unsigned int dimension() const { return dimension_; }

        /** \brief The keypoints. */
        const std::vector<Keypoint> &keypoints() const { return keypoints_; }

        /** \brief The number of keypoints. */
        unsigned int keypointCount() const { return static_cast<unsigned int>(keypoints_.size()); }

        /** \brief Index of the end-effector keypoint. */
        unsigned int endEffector() const { return endEffector_; }

        /** \brief The largest distance of a keypoint centre from the body origin: how far a keypoint moves per
            radian of rotation at most. */
        double leverArm() const;

        /** \brief The radius of the smallest ball about the body origin that contains every sphere. */
        double boundingRadius() const;

        /** \brief The smallest keypoint radius. */
        double minRadius() const;

    private:
        /** \brief 2 or 3. */
        unsigned int dimension_;

        /** \brief The spheres, in the body frame. */
        std::vector<Keypoint> keypoints_;

        /** \brief Index into keypoints_. */
        unsigned int endEffector_;
    };
}  // namespace ompl_ip

#endif
