//! The versions of the measured libraries, read from the workspace's `Cargo.lock`.

/// One `[[package]]` entry: name, version and dependency strings (`"name"` or
/// `"name version"`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Package {
    /// The package name.
    pub name: String,
    /// The version.
    pub version: String,
    /// The dependency entries as written in the lock file.
    pub dependencies: Vec<String>,
}

/// Parses the `[[package]]` entries of a `Cargo.lock` (just the fields above).
pub fn parse(text: &str) -> Vec<Package> {
    let mut packages = Vec::new();
    for block in text.split("[[package]]").skip(1) {
        let mut p = Package::default();
        let mut in_deps = false;
        for line in block.lines().map(str::trim) {
            if in_deps {
                if line.starts_with(']') {
                    in_deps = false;
                } else {
                    p.dependencies
                        .push(line.trim_matches(|c| c == '"' || c == ',').to_string());
                }
            } else if let Some(v) = value(line, "name") {
                p.name = v;
            } else if let Some(v) = value(line, "version") {
                p.version = v;
            } else if line.starts_with("dependencies = [") {
                in_deps = !line.ends_with(']');
            }
        }
        packages.push(p);
    }
    packages
}

fn value(line: &str, key: &str) -> Option<String> {
    let rest = line.strip_prefix(key)?.trim_start().strip_prefix('=')?;
    Some(rest.trim().trim_matches('"').to_string())
}

/// The version of `dependency` as resolved for package `of` (the lock file names the version
/// only when several are present; otherwise the single package of that name).
pub fn dependency_version(packages: &[Package], of: &str, dependency: &str) -> Option<String> {
    let owner = packages.iter().find(|p| p.name == of)?;
    let entry = owner
        .dependencies
        .iter()
        .find(|d| d.split(' ').next() == Some(dependency))?;
    if let Some(v) = entry.split(' ').nth(1) {
        return Some(v.to_string());
    }
    let mut matching = packages.iter().filter(|p| p.name == dependency);
    let first = matching.next()?;
    Some(first.version.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resolves_named_and_versioned_dependencies() {
        let text = r#"
[[package]]
name = "a"
version = "1.0.0"
dependencies = [
 "b 0.2.0",
 "c",
]

[[package]]
name = "b"
version = "0.1.0"

[[package]]
name = "b"
version = "0.2.0"

[[package]]
name = "c"
version = "3.1.4"
"#;
        let p = parse(text);
        assert_eq!(dependency_version(&p, "a", "b").as_deref(), Some("0.2.0"));
        assert_eq!(dependency_version(&p, "a", "c").as_deref(), Some("3.1.4"));
        assert_eq!(dependency_version(&p, "a", "d"), None);
    }
}
