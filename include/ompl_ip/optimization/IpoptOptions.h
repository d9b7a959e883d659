#ifndef OMPL_IP_OPTIMIZATION_IPOPT_OPTIONS_
#define OMPL_IP_OPTIMIZATION_IPOPT_OPTIONS_

#include <map>
#include <string>

namespace ompl_ip
{
    /** \brief How Ipopt solves the trajectory NLP. The common knobs are fields; any other Ipopt option can be
        passed by name and type in the maps (they are applied last). Only the linear solver MUMPS is available
        in Debian's Ipopt 3.11: another `linear_solver` is refused, because ma97 would call exit(1). */
    struct IpoptOptions
    {
        double tolerance{1e-3};              //!< `tol`: the desired convergence tolerance
        double constraintTolerance{1e-4};    //!< `constr_viol_tol`
        double acceptableTolerance{1e-2};    //!< `acceptable_tol`
        int acceptableIterations{5};         //!< `acceptable_iter`
        int maxIterations{300};              //!< `max_iter`
        int printLevel{0};                   //!< `print_level` (0: silent)
        int stallIterations{5};              //!< stop once feasible and the objective changed by less than
        double stallTolerance{1e-3};         //!< stallTolerance (relative) over stallIterations; 0 disables
        bool limitedMemory{false};           //!< `hessian_approximation limited-memory` instead of Gauss-Newton
        std::string muStrategy{"adaptive"};  //!< `mu_strategy`
        std::string muOracle{"loqo"};        //!< `mu_oracle` (with the adaptive strategy)

        std::map<std::string, std::string> stringOptions;  //!< any other string option
        std::map<std::string, int> integerOptions;         //!< any other integer option
        std::map<std::string, double> numericOptions;      //!< any other numeric option
    };
}  // namespace ompl_ip

#endif
