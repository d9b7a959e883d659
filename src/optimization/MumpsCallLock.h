// Private to the library: the process-wide lock around every call into MUMPS (MumpsCallLock.cpp).
#ifndef OMPL_IP_OPTIMIZATION_MUMPS_CALL_LOCK_
#define OMPL_IP_OPTIMIZATION_MUMPS_CALL_LOCK_

namespace ompl_ip
{
    /** \brief How many calls into MUMPS have gone through this library's lock so far (dmumps_c, interposed).
        Sequential MUMPS keeps module-level state, so two calls at once in one process corrupt it; Ipopt 3.14 locks
        each of its calls into MUMPS itself, Ipopt 3.11 does not. Where the dynamic linker resolves Ipopt's calls to
        this library's dmumps_c (the usual case: this library comes before MUMPS in the lookup order), each call
        takes one mutex and Ipopt solves run at once in several threads, taking turns only in MUMPS. */
    unsigned long mumpsCallsThroughLock();
}  // namespace ompl_ip

#endif
