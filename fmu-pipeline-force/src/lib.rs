//! PipelineForce FMU: the pumping force interval generator. Built in the next issue.
