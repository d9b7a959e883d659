#include "ompl_ip/optimization/TrajectoryOptimizer.h"
#include "IpoptAdapter.h"
#include "MumpsCallLock.h"
#include "ompl_ip/util/Exception.h"

#include <ompl/util/Console.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <chrono>
#include <atomic>
#include <mutex>

namespace
{
    /** \brief Whether a solve's calls into MUMPS went through the per-call lock (MumpsCallLock.h). */
    std::atomic<bool> &callsLocked()
    {
        static std::atomic<bool> locked{false};
        return locked;
    }

    /** \brief Serializes whole Ipopt solves, from before the application's creation to after its destruction, until
        one has been seen to call MUMPS through the per-call lock (MumpsCallLock.h); from then on it holds nothing. */
    class WholeSolveLock
    {
    public:
        WholeSolveLock() : lock_(mutex(), std::defer_lock)
        {
            if (!callsLocked().load())
                lock_.lock();
            before_ = ompl_ip::mumpsCallsThroughLock();
        }

        ~WholeSolveLock()
        {
            if (lock_.owns_lock() && ompl_ip::mumpsCallsThroughLock() > before_)
                callsLocked() = true;
        }

        WholeSolveLock(const WholeSolveLock &) = delete;
        WholeSolveLock &operator=(const WholeSolveLock &) = delete;

    private:
        static std::mutex &mutex()
        {
            static std::mutex wholeSolves;
            return wholeSolves;
        }

        std::unique_lock<std::mutex> lock_;
        unsigned long before_{0};
    };

    ompl_ip::OptimizationStatus mapStatus(Ipopt::ApplicationReturnStatus status)
    {
        using S = ompl_ip::OptimizationStatus;
        switch (status)
        {
            case Ipopt::Solve_Succeeded:
                return S::SOLVED;
            case Ipopt::Feasible_Point_Found:
                return S::FEASIBLE;
            case Ipopt::Solved_To_Acceptable_Level:
                return S::ACCEPTABLE;
            case Ipopt::Infeasible_Problem_Detected:
                return S::INFEASIBLE;
            case Ipopt::Maximum_Iterations_Exceeded:
                return S::ITERATION_LIMIT;
            case Ipopt::User_Requested_Stop:
            case Ipopt::Maximum_CpuTime_Exceeded:
                return S::STOPPED;
            case Ipopt::Search_Direction_Becomes_Too_Small:
            case Ipopt::Diverging_Iterates:
            case Ipopt::Restoration_Failed:
            case Ipopt::Error_In_Step_Computation:
            case Ipopt::Not_Enough_Degrees_Of_Freedom:
            case Ipopt::Invalid_Problem_Definition:
            case Ipopt::Invalid_Option:
            case Ipopt::Invalid_Number_Detected:
            case Ipopt::Unrecoverable_Exception:
            case Ipopt::NonIpopt_Exception_Thrown:
            case Ipopt::Insufficient_Memory:
            case Ipopt::Internal_Error:
            default:
                return S::FAILED;
        }
    }
}  // namespace

const char *ompl_ip::toString(OptimizationStatus status)
{
    switch (status)
    {
        case OptimizationStatus::SOLVED:
            return "solved";
        case OptimizationStatus::ACCEPTABLE:
            return "acceptable";
        case OptimizationStatus::STALLED:
            return "stalled";
        case OptimizationStatus::FEASIBLE:
            return "feasible";
        case OptimizationStatus::INFEASIBLE:
            return "infeasible";
        case OptimizationStatus::ITERATION_LIMIT:
            return "iteration limit";
        case OptimizationStatus::STOPPED:
            return "stopped";
        case OptimizationStatus::FAILED:
        default:
            return "failed";
    }
}

bool ompl_ip::endsAtUsableIterate(OptimizationStatus status)
{
    return status == OptimizationStatus::SOLVED || status == OptimizationStatus::ACCEPTABLE ||
           status == OptimizationStatus::STALLED || status == OptimizationStatus::FEASIBLE;
}

bool ompl_ip::TrajectoryOptimizer::solvesRunAtOnce()
{
    return callsLocked().load();
}

ompl_ip::OptimizationResult ompl_ip::TrajectoryOptimizer::optimize(TrajectoryNlp &nlp,
                                                                   const ompl::base::PlannerTerminationCondition &ptc,
                                                                   const IpoptOptions &options,
                                                                   const Progress &progress,
                                                                   const Multipliers *warmStart, const Budget &budget)
{
    // MUMPS as Debian builds it (sequential, with its MPI stub) keeps module-level state (its load balancing), so
    // two calls into it at once in one process corrupt it (a Fortran runtime error ends the process). Each call
    // takes a process-wide lock where Ipopt's calls reach this library's dmumps_c (MumpsCallLock.h); the rest of
    // Ipopt keeps its state per application (its tags are thread-local), so solves then run at once. Until a solve
    // has been seen to call MUMPS through that lock, whole solves are serialized, from the application's creation to
    // its destruction (the lock outlives `app`).
    const WholeSolveLock wholeSolve;
    auto it = options.stringOptions.find("linear_solver");
    if (it != options.stringOptions.end() && it->second != "mumps")
        OMPL_IP_THROW("Ipopt's linear_solver must be mumps on this stack, not " + it->second);

    const auto begin = std::chrono::steady_clock::now();
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    Ipopt::OptionsList &list = *app->Options();
    // Every option is checked as it is set (Ipopt returns false for an unknown name or a bad value).
    std::string rejected;
    auto check = [&rejected](bool accepted, const std::string &key, const std::string &value)
    {
        if (!accepted)
            rejected += (rejected.empty() ? "" : ", ") + key + "=" + value;
    };
    auto setString = [&](const std::string &key, const std::string &value)
    { check(list.SetStringValue(key, value), key, value); };
    auto setInteger = [&](const std::string &key, int value)
    { check(list.SetIntegerValue(key, value), key, std::to_string(value)); };
    auto setNumber = [&](const std::string &key, double value)
    { check(list.SetNumericValue(key, value), key, std::to_string(value)); };
    setInteger("print_level", options.printLevel);
    setString("sb", "yes");
    setNumber("tol", options.tolerance);
    setNumber("constr_viol_tol", options.constraintTolerance);
    setNumber("acceptable_tol", options.acceptableTolerance);
    setInteger("acceptable_iter", options.acceptableIterations);
    setInteger("max_iter", options.maxIterations);
    setString("mu_strategy", options.muStrategy);
    if (options.muStrategy == "adaptive")
        setString("mu_oracle", options.muOracle);
    setString("hessian_approximation", options.limitedMemory ? "limited-memory" : "exact");
    const bool warm = warmStart && warmStart->fits(nlp.variableCount(), nlp.constraintCount());
    if (warm)
        setString("warm_start_init_point", "yes");
    for (const auto &[key, value] : options.stringOptions)
        setString(key, value);
    for (const auto &[key, value] : options.integerOptions)
        setInteger(key, value);
    for (const auto &[key, value] : options.numericOptions)
        setNumber(key, value);

    OptimizationResult result;
    // An empty file name: Ipopt reads no ipopt.opt from the working directory behind our options' back.
    if (!rejected.empty() || app->Initialize(std::string()) != Ipopt::Solve_Succeeded)
    {
        result.ipoptStatus = Ipopt::Invalid_Option;
        result.message =
            rejected.empty() ? std::string("Ipopt's Initialize() failed") : "Ipopt rejected the option(s) " + rejected;
        OMPL_ERROR("%s", result.message.c_str());
        return result;
    }
    Ipopt::SmartPtr<IpoptAdapter> adapter =
        new IpoptAdapter(nlp, ptc, progress, options, warm ? warmStart : nullptr, budget);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(adapter));
    result.ipoptStatus = static_cast<int>(status);
    result.status = adapter->stalled()       ? OptimizationStatus::STALLED
                    : adapter->budgetEnded() ? OptimizationStatus::ITERATION_LIMIT
                                             : mapStatus(status);
    result.iterations = adapter->iterations();
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics(); Ipopt::IsValid(statistics))
        result.iterations = static_cast<unsigned int>(statistics->IterationCount());
    if (!adapter->finalized())
    {
        std::vector<double> x(nlp.variableCount());
        nlp.initialPoint(x.data());
        nlp.setVariables(x.data());
    }
    result.objective = nlp.objective();
    result.constraintViolation = nlp.constraintViolation();
    result.evaluationTime = adapter->evaluationTime();
    result.linearSolverTime = adapter->linearSolverTime();
    result.barrier = adapter->barrier();
    result.multipliers = std::move(adapter->multipliers());
    result.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return result;
}
