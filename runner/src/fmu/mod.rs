//! Loading an FMI 2.0 Co-Simulation FMU: safe unzip, model description, binary and instances.
pub mod archive;
pub mod description;
pub mod instance;
pub mod simulator;

pub use archive::{extract, ArchiveError, ArchiveLimits};
pub use description::{Causality, ModelDescription, ScalarVariable, VarType, Variability};
pub use instance::{FmiError, FmuLibrary, Instance, LoadError};
pub use simulator::Simulator;

use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Any failure to open an FMU before a case runs.
#[derive(Debug, thiserror::Error)]
pub enum OpenError {
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    #[error(transparent)]
    Description(#[from] description::DescriptionError),
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error("cannot create a temporary folder for the FMU: {0}")]
    Temp(std::io::Error),
}

/// Where an FMU's files are: a temporary folder of its own (removed on drop), or a folder that
/// another process unpacked it into and owns (a case worker borrows its parent's).
pub enum Folder {
    Own(tempfile::TempDir),
    Borrowed(PathBuf),
}

impl Folder {
    pub fn path(&self) -> &Path {
        match self {
            Folder::Own(d) => d.path(),
            Folder::Borrowed(p) => p,
        }
    }
}

/// An unpacked FMU with its model description.
pub struct Fmu {
    pub path: PathBuf,
    pub description: ModelDescription,
    pub description_xml: String,
    pub dir: Folder,
}

impl Fmu {
    /// Unpacks and parses `path`; does not load the binary.
    pub fn open(path: &Path) -> Result<Self, OpenError> {
        let dir = tempfile::Builder::new().prefix("fmurunner-").tempdir().map_err(OpenError::Temp)?;
        archive::extract(path, dir.path(), ArchiveLimits::default())?;
        Self::described(path, Folder::Own(dir))
    }

    /// The FMU `path` as already unpacked into `dir` by another process, which keeps the folder;
    /// parses the model description there.
    pub fn unpacked(path: &Path, dir: &Path) -> Result<Self, OpenError> {
        Self::described(path, Folder::Borrowed(dir.to_path_buf()))
    }

    fn described(path: &Path, dir: Folder) -> Result<Self, OpenError> {
        let md_path = dir.path().join("modelDescription.xml");
        let description_xml = description::read_bounded(&md_path, &path.join("modelDescription.xml"))?;
        let description = ModelDescription::parse(&description_xml, &path.join("modelDescription.xml"))?;
        Ok(Self { path: path.to_path_buf(), description, description_xml, dir })
    }

    /// dlopens the binary and resolves every fmi2 function.
    pub fn load(&self) -> Result<Arc<FmuLibrary>, LoadError> {
        FmuLibrary::load(self.dir.path(), &self.description, &self.path)
    }
}
