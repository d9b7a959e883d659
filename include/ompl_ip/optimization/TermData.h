#ifndef OMPL_IP_OPTIMIZATION_TERM_DATA_
#define OMPL_IP_OPTIMIZATION_TERM_DATA_

namespace ompl_ip
{
    /** \brief What a term (CostTerm, ConstraintTerm) computes while it evaluates and keeps between its calls:
        scratch, and what curvature() reuses from evaluate() at the same point. A term creates its data
        (createData()) for every NLP it is part of, and the NLP keeps it beside its TrajectoryEvaluation, so the
        term itself holds only its model and stays immutable and shareable (Crocoddyl's model/data split). Terms
        with nothing to keep use this empty base. */
    struct TermData
    {
        virtual ~TermData() = default;
    };
}  // namespace ompl_ip

#endif
