// The fuzzers' findings and a sample of their corpus, replayed on every build (fuzz/regression/, made by
// fuzz/run_fuzzers.sh): every input is read or refused with an InputError naming its file — never a crash, an
// abort, another exception or a NaN in what was read (FuzzEntries.h checks the last two).

#include "FuzzEntries.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;
using ompl_ip::fuzz::Outcome;

namespace
{
    const fs::path regression = fs::path(OMPL_IP_SOURCE_DIR) / "fuzz" / "regression";

    std::string contents(const fs::path &file)
    {
        std::ifstream in(file, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    /** Replays every file of regression/\e reader through \e read; returns how many were read and refused. */
    template <typename Read>
    std::pair<int, int> replay(const std::string &reader, Read read)
    {
        int accepted = 0, refused = 0;
        for (const fs::directory_entry &entry : fs::directory_iterator(regression / reader))
        {
            const std::string bytes = contents(entry.path());
            std::string message;
            EXPECT_NO_THROW({
                const Outcome outcome =
                    read(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size(), &message);
                (outcome == Outcome::READ ? accepted : refused) += 1;
            }) << entry.path();
        }
        return {accepted, refused};
    }
}  // namespace

TEST(FuzzReplay, ProblemFiles)
{
    const auto [accepted, refused] =
        replay("problem", [](const std::uint8_t *data, std::size_t size, std::string *message)
               { return ompl_ip::fuzz::problemFile(data, size, "/nonexistent/fuzz/problem.cfg", message); });
    EXPECT_GT(accepted + refused, 50) << "the corpus is missing";
    EXPECT_GT(refused, 0);
    EXPECT_GT(accepted, 0);
}

TEST(FuzzReplay, PathFiles)
{
    const auto [accepted, refused] = replay("path", ompl_ip::fuzz::pathFile);
    EXPECT_GT(accepted + refused, 50) << "the corpus is missing";
    EXPECT_GT(refused, 0);
    EXPECT_GT(accepted, 0);
}

TEST(FuzzReplay, MeshFiles)
{
    const auto [accepted, refused] = replay("mesh", ompl_ip::fuzz::meshFile);
    EXPECT_GT(accepted + refused, 20) << "the corpus is missing";
    EXPECT_GT(refused, 0);
    EXPECT_GT(accepted, 0);
}

TEST(FuzzReplay, TheEntriesRefuseWhatTheyMustAndNameTheFile)
{
    std::string message;
    const std::string bad = "[problem]\nstart.x = nan\n";
    EXPECT_EQ(ompl_ip::fuzz::problemFile(reinterpret_cast<const std::uint8_t *>(bad.data()), bad.size(),
                                         "/nonexistent/fuzz/problem.cfg", &message),
              Outcome::REFUSED);
    EXPECT_NE(message.find("/nonexistent/fuzz/problem.cfg"), std::string::npos) << message;
    const std::string path = std::string(1, '\0') + "0 0 nan\n";
    EXPECT_EQ(ompl_ip::fuzz::pathFile(reinterpret_cast<const std::uint8_t *>(path.data()), path.size(), &message),
              Outcome::REFUSED);
    EXPECT_NE(message.find("input.path:1"), std::string::npos) << message;
    const std::string good = std::string(1, '\0') + "0 0 0\n1 1 0.5\n";
    EXPECT_EQ(ompl_ip::fuzz::pathFile(reinterpret_cast<const std::uint8_t *>(good.data()), good.size()), Outcome::READ);
    const std::string mesh = std::string(1, '\0') + "solid x\nendsolid x\n";
    EXPECT_EQ(ompl_ip::fuzz::meshFile(reinterpret_cast<const std::uint8_t *>(mesh.data()), mesh.size(), &message),
              Outcome::REFUSED);
}
