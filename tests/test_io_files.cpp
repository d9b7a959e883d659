#include "CliRunner.h"

#include "ompl_ip/geometry/SceneSpaceInformation.h"
#include "ompl_ip/io/JsonObject.h"
#include "ompl_ip/io/PathFile.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/base/ScopedState.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace ompl_ip;

TEST(PathFile, RoundTripSE2AndSE3)
{
    for (unsigned int dim : {2u, 3u})
    {
        auto scene = std::make_shared<Scene>(dim, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1),
                                             std::vector<OrientedBox>{}, KeypointRobot::bar(dim, 0.5, 0.1, 3));
        auto si = createSpaceInformation(scene);
        ompl::geometric::PathGeometric path(si);
        ompl::base::ScopedState<> s(si);
        for (int i = 0; i < 5; ++i)
        {
            s.random();
            path.append(s.get());
        }
        const std::string file = test::temporaryDirectory() + "/p.path";
        path_file::write(file, path, dim);
        const ompl::geometric::PathGeometric read = path_file::read(file, si, dim);
        ASSERT_EQ(read.getStateCount(), 5u);
        for (std::size_t i = 0; i < 5; ++i)
            EXPECT_LT(si->distance(read.getState(i), path.getState(i)), 1e-12);
        // One state a line with 3 (SE(2)) or 7 (SE(3)) numbers.
        std::istringstream first(test::readText(file));
        std::string line;
        std::getline(first, line);
        std::istringstream fields(line);
        int count = 0;
        double x;
        while (fields >> x)
            ++count;
        EXPECT_EQ(count, dim == 2 ? 3 : 7);
    }
}

TEST(PathFile, BadFilesNameTheLine)
{
    auto scene = std::make_shared<Scene>(2, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1),
                                         std::vector<OrientedBox>{}, KeypointRobot::bar(2, 0.5, 0.1, 3));
    auto si = createSpaceInformation(scene);
    const std::string dir = test::temporaryDirectory();
    test::writeText(dir + "/a.path", "0 0 0\n0.5 0.5\n");
    test::writeText(dir + "/b.path", "0 0 0\n0 nan 0\n");
    test::writeText(dir + "/c.path", "\n\n");
    EXPECT_THROW(path_file::read(dir + "/missing.path", si, 2), InputError);
    try
    {
        path_file::read(dir + "/a.path", si, 2);
        ADD_FAILURE();
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("a.path:2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(path_file::read(dir + "/b.path", si, 2), InputError);
    EXPECT_THROW(path_file::read(dir + "/c.path", si, 2), InputError);
    EXPECT_THROW(writeFileAtomically("/nonexistent/dir/x.path", "x"), InputError);
}

TEST(JsonObject, EscapesAndWritesNullForNonFinite)
{
    JsonObject json;
    json.add("s", "a\"b\\c\nd").add("b", true).add("x", 1.5).add("nan", std::nan("")).add("n", 3LL);
    json.add("none", std::optional<long long>());
    EXPECT_EQ(json.str(), R"({"s": "a\"b\\c\nd", "b": true, "x": 1.5, "nan": null, "n": 3, "none": null})");
}
