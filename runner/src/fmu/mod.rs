//! Loading an FMI 2.0 Co-Simulation FMU: safe unzip, model description, binary and instances.
pub mod archive;
pub mod description;
pub mod instance;

pub use archive::{extract, ArchiveError, ArchiveLimits};
pub use description::{Causality, ModelDescription, ScalarVariable, VarType, Variability};
pub use instance::{FmiError, FmuLibrary, Instance, LoadError};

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

/// An FMU unpacked into a temporary folder (removed on drop) with its model description.
pub struct Fmu {
    pub path: PathBuf,
    pub description: ModelDescription,
    pub description_xml: String,
    pub dir: tempfile::TempDir,
}

impl Fmu {
    /// Unpacks and parses `path`; does not load the binary.
    pub fn open(path: &Path) -> Result<Self, OpenError> {
        let dir = tempfile::Builder::new().prefix("fmurunner-").tempdir().map_err(OpenError::Temp)?;
        archive::extract(path, dir.path(), ArchiveLimits::default())?;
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
