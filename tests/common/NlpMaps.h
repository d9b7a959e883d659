#ifndef OMPL_IP_TESTS_NLP_MAPS_
#define OMPL_IP_TESTS_NLP_MAPS_

#include "ompl_ip/optimization/TrajectoryNlp.h"
#include "ompl_ip/util/DifferentiableMap.h"

namespace ompl_ip
{
    namespace test
    {
        /** \brief The NLP's objective as a DifferentiableMap R^N -> R (Jacobian: the gradient), so the shared
            finite-difference checker verifies it. */
        class NlpObjectiveMap : public DifferentiableMap
        {
        public:
            explicit NlpObjectiveMap(TrajectoryNlp &nlp) : nlp_(nlp) {}
            unsigned int inputDimension() const override { return nlp_.variableCount(); }
            unsigned int outputDimension() const override { return 1; }
            std::string name() const override { return "TrajectoryNlp objective"; }
            void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override
            {
                const Eigen::VectorXd copy = x;
                nlp_.setVariables(copy.data());
                value[0] = nlp_.objective();
            }
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> J) const override
            {
                const Eigen::VectorXd copy = x;
                nlp_.setVariables(copy.data());
                Eigen::VectorXd g(x.size());
                nlp_.gradient(g.data());
                J = g.transpose();
            }

        private:
            TrajectoryNlp &nlp_;
        };

        /** \brief The NLP's constraints as a DifferentiableMap R^N -> R^m, the sparse Jacobian made dense. */
        class NlpConstraintMap : public DifferentiableMap
        {
        public:
            explicit NlpConstraintMap(TrajectoryNlp &nlp) : nlp_(nlp) {}
            unsigned int inputDimension() const override { return nlp_.variableCount(); }
            unsigned int outputDimension() const override { return nlp_.constraintCount(); }
            std::string name() const override { return "TrajectoryNlp constraints"; }
            void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override
            {
                const Eigen::VectorXd copy = x;
                nlp_.setVariables(copy.data());
                Eigen::VectorXd g(nlp_.constraintCount());
                nlp_.constraints(g.data());
                value = g;
            }
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> J) const override
            {
                const Eigen::VectorXd copy = x;
                nlp_.setVariables(copy.data());
                std::vector<int> rows(nlp_.jacobianNonzeroCount()), columns(rows.size());
                std::vector<double> values(rows.size());
                nlp_.jacobianStructure(rows.data(), columns.data());
                nlp_.jacobianValues(values.data());
                J.setZero();
                for (std::size_t e = 0; e < rows.size(); ++e)
                    J(rows[e], columns[e]) += values[e];
            }

        private:
            TrajectoryNlp &nlp_;
        };

        /** \brief The NLP's weighted residuals as a DifferentiableMap (dense), whose J^T J the Gauss-Newton
            Hessian must equal. */
        class NlpResidualMap : public DifferentiableMap
        {
        public:
            explicit NlpResidualMap(TrajectoryNlp &nlp) : nlp_(nlp)
            {
                Eigen::VectorXd r;
                nlp_.weightedResiduals(r, nullptr);
                size_ = static_cast<unsigned int>(r.size());
            }
            unsigned int inputDimension() const override { return nlp_.variableCount(); }
            unsigned int outputDimension() const override { return size_; }
            std::string name() const override { return "TrajectoryNlp weighted residuals"; }
            void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override
            {
                const Eigen::VectorXd copy = x;
                nlp_.setVariables(copy.data());
                Eigen::VectorXd r;
                nlp_.weightedResiduals(r, nullptr);
                value = r;
            }
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> J) const override
            {
                const Eigen::VectorXd copy = x;
                nlp_.setVariables(copy.data());
                Eigen::VectorXd r;
                Eigen::MatrixXd dense;
                nlp_.weightedResiduals(r, &dense);
                J = dense;
            }

        private:
            TrajectoryNlp &nlp_;
            unsigned int size_;
        };

        /** \brief The gradient of the constraints weighted by fixed multipliers, \f$ x \mapsto J(x)^T \lambda \f$, as a
            DifferentiableMap whose Jacobian is the NLP's constraint curvature (hessianValues() with objective factor
            0 and these multipliers, made symmetric): where the curvature a term offers is exact, the shared
            finite-difference checker verifies it. */
        class NlpCurvatureMap : public DifferentiableMap
        {
        public:
            NlpCurvatureMap(TrajectoryNlp &nlp, std::vector<double> multipliers)
                : nlp_(nlp), multipliers_(std::move(multipliers))
            {
            }
            unsigned int inputDimension() const override { return nlp_.variableCount(); }
            unsigned int outputDimension() const override { return nlp_.variableCount(); }
            std::string name() const override { return "TrajectoryNlp constraint curvature"; }
            void evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> value) const override
            {
                Eigen::MatrixXd J(nlp_.constraintCount(), nlp_.variableCount());
                NlpConstraintMap(nlp_).jacobian(x, J);
                value = J.transpose() * Eigen::Map<const Eigen::VectorXd>(multipliers_.data(), multipliers_.size());
            }
            void jacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::MatrixXd> H) const override
            {
                const Eigen::VectorXd copy = x;
                nlp_.setVariables(copy.data());
                std::vector<int> rows(nlp_.hessianNonzeroCount()), columns(rows.size());
                std::vector<double> values(rows.size());
                nlp_.hessianStructure(rows.data(), columns.data());
                nlp_.hessianValues(0.0, multipliers_.data(), values.data());
                H.setZero();
                for (std::size_t e = 0; e < rows.size(); ++e)
                {
                    H(rows[e], columns[e]) += values[e];
                    if (rows[e] != columns[e])
                        H(columns[e], rows[e]) += values[e];
                }
            }

        private:
            TrajectoryNlp &nlp_;
            std::vector<double> multipliers_;
        };
    }  // namespace test
}  // namespace ompl_ip

#endif
