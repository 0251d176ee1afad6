//! The files each command's options will write and read ([`FilePlan`]), so that the dispatcher
//! refuses colliding paths before any work.

use super::*;
use crate::output::plan::FilePlan;

impl SimulateOptions {
    pub fn files(&self) -> FilePlan {
        let mut plan = FilePlan::new();
        if let Some(csv) = &self.csv {
            plan = plan.table("out", csv);
        }
        if let Some(plot) = &self.plot {
            plan = plan.output("plot", plot);
        }
        plan
    }
}

impl SteadyOptions {
    pub fn files(&self) -> FilePlan {
        match &self.csv {
            Some(csv) => FilePlan::new().table("csv", csv),
            None => FilePlan::new(),
        }
    }
}

impl SweepOptions {
    pub fn files(&self) -> FilePlan {
        let mut plan = FilePlan::new().table("out", &self.csv);
        if let Some(summary) = &self.summary {
            plan = plan.output("summary", summary);
        }
        if let Some(plot) = &self.plot {
            plan = plan.output("plot", plot);
        }
        plan
    }
}

impl ContinueOptions {
    pub fn files(&self) -> FilePlan {
        let plan = FilePlan::new().table("out", &self.csv);
        match &self.plot {
            Some(plot) => plan.output("plot", plot),
            None => plan,
        }
    }
}

impl MeanaccOptions {
    pub fn files(&self) -> FilePlan {
        match &self.plot {
            Some(plot) => FilePlan::new().picture_with_data("plot", plot),
            None => FilePlan::new(),
        }
    }
}

impl ReversalOptions {
    pub fn files(&self) -> FilePlan {
        match &self.plot {
            Some(plot) => FilePlan::new().picture_with_data("plot", plot),
            None => FilePlan::new(),
        }
    }
}

impl MapOptions {
    pub fn files(&self) -> FilePlan {
        // a shard of several writes its rows only; the merge draws the picture
        let mut plan = FilePlan::new();
        if self.shard.n == 1 {
            plan = plan.output("out", &self.picture);
        }
        if self.csv == self.picture.with_extension("csv") {
            let sidecar = crate::output::files::sidecar_path(&self.csv);
            plan.derived("out", "data (CSV)", &self.csv)
                .derived("out", "data's sidecar", &sidecar)
        } else {
            plan.table("csv", &self.csv)
        }
    }
}

impl MergeOptions {
    pub fn files(&self) -> FilePlan {
        let mut plan = FilePlan::new();
        for shard in &self.shards {
            let sidecar = crate::output::files::sidecar_path(shard);
            plan = plan
                .input("shards", format!("shard `{}`", shard.display()), shard)
                .input(
                    "shards",
                    format!("the sidecar of shard `{}`", shard.display()),
                    &sidecar,
                );
        }
        plan = plan.table("out", &self.csv);
        if let Some(summary) = &self.summary {
            plan = plan.output("summary", summary);
        }
        match (&self.picture, &self.summary) {
            (Some(picture), _) => plan.output("picture", picture),
            // a map's merge draws its picture beside the CSV (a sweep's, with --summary, none)
            (None, None) => plan.derived(
                "out",
                "picture (drawn when the shards are a map's)",
                &self.csv.with_extension("png"),
            ),
            (None, Some(_)) => plan,
        }
    }
}
